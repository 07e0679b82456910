#include "sim/io/frame_builder.hpp"

#include <algorithm>

namespace sim::io {
namespace {

/// A 3-component field (z = 0 in 2D) of value(i).
template <int D, class Value>
FieldSource vector_field(const std::string& name, Value value) {
  return {name, 3, [value](std::size_t begin, std::size_t end, double* out) {
            for (std::size_t i = begin; i < end; ++i, out += 3) {
              const Vec3 y = to3<D>(value(i));
              out[0] = y.x(), out[1] = y.y(), out[2] = y.z();
            }
          }};
}

template <int D>
FieldSource vector_field(const std::string& name, const std::vector<Vec<D>>& v) {
  return vector_field<D>(name, [&v](std::size_t i) { return v[i]; });
}

/// A 1-component field of value(i).
template <class Value>
FieldSource scalar_field(const std::string& name, Value value) {
  return {name, 1, [value](std::size_t begin, std::size_t end, double* out) {
            for (std::size_t i = begin; i < end; ++i) *out++ = value(i);
          }};
}

template <class T>
FieldSource scalar_field(const std::string& name, const std::vector<T>& v) {
  return scalar_field(name, [&v](std::size_t i) { return static_cast<double>(v[i]); });
}

FieldSource tensor_field(const std::string& name, const std::vector<Mat3>& v) {
  return {name, 6, [&v](std::size_t begin, std::size_t end, double* out) {
            for (std::size_t i = begin; i < end; ++i, out += 6) {
              const Mat3& s = v[i];
              out[0] = s(0, 0), out[1] = s(1, 1), out[2] = s(2, 2), out[3] = s(0, 1), out[4] = s(1, 2),
              out[5] = s(0, 2);
            }
          }};
}

}  // namespace

template <int D>
FrameSource frame_source(const Solver<D>& solver, const std::vector<std::string>& fields,
                         double time_since_contact) {
  const Particles<D>& p = solver.particles();
  FrameSource fr;
  fr.time = solver.time();
  fr.time_since_contact = time_since_contact;
  fr.step = solver.steps();
  // Ghost copies of other processes' particles are their owners' to write.
  fr.id = std::span<const std::int64_t>(p.id).first(p.owned());
  fr.fields.push_back(vector_field<D>("position", p.x));
  fr.fields.push_back(scalar_field("mass", p.mass));
  auto want = [&](const char* f) { return std::find(fields.begin(), fields.end(), f) != fields.end(); };
  if (want("velocity"))  // at the frame's time, not the integrator's half step
    fr.fields.push_back(
        vector_field<D>("velocity", [&solver](std::size_t i) { return solver.synchronized_velocity(i); }));
  if (want("acceleration")) fr.fields.push_back(vector_field<D>("acceleration", p.a));
  if (want("density")) fr.fields.push_back(scalar_field("density", p.rho));
  if (want("pressure")) fr.fields.push_back(scalar_field("pressure", p.pressure));
  if (want("stress")) fr.fields.push_back(tensor_field("stress", p.stress));
  if (want("von_mises"))
    fr.fields.push_back(scalar_field("von_mises", [&p](std::size_t i) { return von_mises(p.stress[i]); }));
  // Damage fields exist only when the damage term is on.
  // (asked of the scene, not the arrays: a process of a spread run may hold no particle).
  const bool damage = solver.term("damage") != nullptr;
  if (damage) fr.fields.push_back(scalar_field("damage", p.damage));
  if (want("effective_strain") && damage)
    fr.fields.push_back(scalar_field("effective_strain", p.effective_strain));
  if (want("body")) fr.fields.push_back(scalar_field("body", p.body));
  if (want("material")) fr.fields.push_back(scalar_field("material", p.material));
  return fr;
}

template FrameSource frame_source<2>(const Solver<2>&, const std::vector<std::string>&, double);
template FrameSource frame_source<3>(const Solver<3>&, const std::vector<std::string>&, double);

}  // namespace sim::io
