#include "core/particles.hpp"

#include <algorithm>
#include <numbers>

namespace regolith::core {

namespace {
template <class T>
void applyOrder(std::vector<T>& v, const std::vector<std::size_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v.swap(out);
}
}  // namespace

void Particles::reserve(std::size_t n) {
  for (auto* v : {&x, &y, &vx, &vy, &w, &theta, &fx, &fy, &tq, &r, &m, &inv_m, &inv_i})
    v->reserve(n);
  id.reserve(n);
}

std::size_t Particles::add(std::uint32_t pid, double px, double py, double radius,
                           double density, double thickness) {
  const double mass = density * std::numbers::pi * radius * radius * thickness;
  id.push_back(pid);
  x.push_back(px);
  y.push_back(py);
  for (auto* v : {&vx, &vy, &w, &theta, &fx, &fy, &tq}) v->push_back(0.0);
  r.push_back(radius);
  m.push_back(mass);
  inv_m.push_back(1.0 / mass);
  inv_i.push_back(2.0 / (mass * radius * radius));
  return id.size() - 1;
}

void Particles::permute(const std::vector<std::size_t>& order) {
  applyOrder(id, order);
  for (auto* v : {&x, &y, &vx, &vy, &w, &theta, &fx, &fy, &tq, &r, &m, &inv_m, &inv_i})
    applyOrder(*v, order);
}

double Particles::minMass() const { return m.empty() ? 0.0 : *std::min_element(m.begin(), m.end()); }
double Particles::maxRadius() const { return r.empty() ? 0.0 : *std::max_element(r.begin(), r.end()); }
double Particles::minRadius() const { return r.empty() ? 0.0 : *std::min_element(r.begin(), r.end()); }

}  // namespace regolith::core
