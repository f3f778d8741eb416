#include "analysis/headless.hpp"

#include <X11/Xlib.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

namespace regolith::analysis {
namespace {

volatile sig_atomic_t g_xvfb_pid = 0;
std::string g_display;

bool canOpen(const char* display) {
  if (display == nullptr || *display == '\0') return false;
  Display* d = XOpenDisplay(display);
  if (d == nullptr) return false;
  XCloseDisplay(d);
  return true;
}

// A fatal signal must not leave the server behind; it is re-raised once Xvfb is gone.
void onSignal(int sig) {
  if (g_xvfb_pid > 0) kill(static_cast<pid_t>(g_xvfb_pid), SIGTERM);
  signal(sig, SIG_DFL);
  raise(sig);
}

void atExit() {
  stopXvfb();
}

// Starts `Xvfb -displayfd` (it picks a free display number and writes it once it accepts
// connections) and returns ":N".
std::string startXvfb() {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("Xvfb: pipe failed");
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("Xvfb: fork failed");
  if (pid == 0) {
    close(fds[0]);
    // Dies with us even after a kill -9.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(1);
    const int devnull = open("/dev/null", O_RDWR);
    if (devnull >= 0) {
      dup2(devnull, 0);
      dup2(devnull, 1);
      dup2(devnull, 2);
    }
    const std::string fd = std::to_string(fds[1]);
    execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1600x1200x24", "-nolisten",
           "tcp", "-noreset", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[1]);
  g_xvfb_pid = pid;
  std::string number;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (number.find('\n') == std::string::npos) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0) break;
    pollfd p{fds[0], POLLIN, 0};
    const int r = poll(&p, 1, static_cast<int>(left));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    char buf[32];
    const ssize_t n = read(fds[0], buf, sizeof buf);
    if (n <= 0) break;  // Xvfb exited (not installed, or failed to start)
    number.append(buf, static_cast<std::size_t>(n));
  }
  close(fds[0]);
  while (!number.empty() && (number.back() == '\n' || number.back() == ' ')) number.pop_back();
  if (number.empty()) {
    stopXvfb();
    throw std::runtime_error(
        "no X display and Xvfb could not be started (Debian: apt-get install xvfb xauth)");
  }
  return ":" + number;
}

}  // namespace

std::string ensureDisplay() {
  if (!g_display.empty()) return g_display;
  const char* forced = std::getenv("REGOLITH_XVFB");
  const bool force = forced != nullptr && std::string(forced) == "1";
  const char* current = std::getenv("DISPLAY");
  if (!force && canOpen(current)) {
    g_display = current;
    return g_display;
  }
  std::atexit(atExit);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGABRT, SIGSEGV}) signal(sig, onSignal);
  g_display = startXvfb();
  setenv("DISPLAY", g_display.c_str(), 1);
  // -displayfd reports once the server listens; one connection confirms it.
  for (int i = 0; i < 100 && !canOpen(g_display.c_str()); ++i) usleep(50000);
  if (!canOpen(g_display.c_str())) {
    stopXvfb();
    throw std::runtime_error(fmt::format("Xvfb started on {} but cannot be opened", g_display));
  }
  spdlog::info("no usable display: started Xvfb {} (pid {}) for this command", g_display,
               static_cast<long>(g_xvfb_pid));
  return g_display;
}

bool ownsXvfb() {
  return g_xvfb_pid > 0;
}

void stopXvfb() {
  const pid_t pid = static_cast<pid_t>(g_xvfb_pid);
  if (pid <= 0) return;
  g_xvfb_pid = 0;
  kill(pid, SIGTERM);
  int status = 0;
  for (int i = 0; i < 100; ++i) {
    if (waitpid(pid, &status, WNOHANG) == pid) return;
    usleep(20000);
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
}

}  // namespace regolith::analysis
