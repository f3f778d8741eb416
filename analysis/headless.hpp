#pragma once
// An X server for VTK. Debian's VTK renders only through X (vtkXOpenGLRenderWindow), even
// off-screen, so commands that draw call ensureDisplay() first: with no usable $DISPLAY it starts
// a private Xvfb for the life of the process, and stops it (by pid) at exit or on a signal.
#include <string>

namespace regolith::analysis {

// Returns the display in use (":N"). Starts Xvfb when $DISPLAY is unset or cannot be opened, or
// when REGOLITH_XVFB=1. Throws std::runtime_error when no X server can be had.
std::string ensureDisplay();

// True when this process started its own Xvfb.
bool ownsXvfb();

// Stops the Xvfb this process started (no-op otherwise); also run at exit.
void stopXvfb();

}  // namespace regolith::analysis
