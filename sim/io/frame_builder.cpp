#include "sim/io/frame_builder.hpp"

#include <algorithm>

namespace sim::io {
namespace {

/// A 3-component field (z = 0 in 2D) of value(i) for every particle.
template <int D, class Value>
FrameField vector_field(const std::string& name, std::size_t n, Value&& value) {
  FrameField f{name, 3, {}};
  f.data.reserve(n * 3);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 y = to3<D>(value(i));
    f.data.insert(f.data.end(), {y.x(), y.y(), y.z()});
  }
  return f;
}

template <int D>
FrameField vector_field(const std::string& name, const std::vector<Vec<D>>& v) {
  return vector_field<D>(name, v.size(), [&](std::size_t i) { return v[i]; });
}

template <class T>
FrameField scalar_field(const std::string& name, const std::vector<T>& v) {
  FrameField f{name, 1, {}};
  f.data.assign(v.begin(), v.end());
  return f;
}

FrameField tensor_field(const std::string& name, const std::vector<Mat3>& v) {
  FrameField f{name, 6, {}};
  f.data.reserve(v.size() * 6);
  for (const auto& s : v) f.data.insert(f.data.end(), {s(0, 0), s(1, 1), s(2, 2), s(0, 1), s(1, 2), s(0, 2)});
  return f;
}

}  // namespace

template <int D>
Frame make_frame(const Solver<D>& solver, const std::vector<std::string>& fields, double time_since_contact) {
  const Particles<D>& p = solver.particles();
  Frame fr;
  fr.time = solver.time();
  fr.time_since_contact = time_since_contact;
  fr.step = solver.steps();
  fr.id = p.id;
  fr.fields.push_back(vector_field<D>("position", p.x));
  fr.fields.push_back(scalar_field("mass", p.mass));
  auto want = [&](const char* f) { return std::find(fields.begin(), fields.end(), f) != fields.end(); };
  if (want("velocity"))  // at the frame's time, not the integrator's half step
    fr.fields.push_back(vector_field<D>("velocity", p.size(),
                                        [&](std::size_t i) { return solver.synchronized_velocity(i); }));
  if (want("acceleration")) fr.fields.push_back(vector_field<D>("acceleration", p.a));
  if (want("density")) fr.fields.push_back(scalar_field("density", p.rho));
  if (want("pressure")) fr.fields.push_back(scalar_field("pressure", p.pressure));
  if (want("stress")) fr.fields.push_back(tensor_field("stress", p.stress));
  if (want("von_mises")) {
    FrameField f{"von_mises", 1, {}};
    f.data.reserve(p.stress.size());
    for (const auto& s : p.stress) f.data.push_back(von_mises(s));
    fr.fields.push_back(std::move(f));
  }
  // Damage fields exist only when the damage term is on.
  // (asked of the scene, not the arrays: a process of a spread run may hold no particle).
  const bool damage = solver.term("damage") != nullptr;
  if (damage) fr.fields.push_back(scalar_field("damage", p.damage));
  if (want("effective_strain") && damage)
    fr.fields.push_back(scalar_field("effective_strain", p.effective_strain));
  if (want("body")) fr.fields.push_back(scalar_field("body", p.body));
  if (want("material")) fr.fields.push_back(scalar_field("material", p.material));
  // Ghost copies of other processes' particles are their owners' to write.
  fr.id.resize(p.owned());
  for (auto& f : fr.fields) f.data.resize(p.owned() * f.components);
  return fr;
}

template Frame make_frame<2>(const Solver<2>&, const std::vector<std::string>&, double);
template Frame make_frame<3>(const Solver<3>&, const std::vector<std::string>&, double);

}  // namespace sim::io
