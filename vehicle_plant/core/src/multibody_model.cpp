#include "ifom/plant/multibody_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace ifom::plant {

namespace {

constexpr std::size_t kSides = 2;
constexpr std::size_t kAxles = 2;
constexpr int kNone = -1; // no input

void require(bool condition, const char *what) {
  if (!condition) {
    throw std::invalid_argument(std::string("multibody model: ") + what);
  }
}

// DOF index of bogie b's lateral, vertical, roll, pitch.
constexpr std::size_t bogie_dof(std::size_t bogie, std::size_t offset) {
  return kFrontLateral + 4 * bogie + offset;
}

// +1 on the left (y > 0), -1 on the right.
constexpr double side_sign(std::size_t side) {
  return side == 0 ? 1.0 : -1.0;
}

// Adds an element's generalized force, -sign (n - preload) b, for its force n [N].
void distribute(const MultibodyModel::Element &e, double n, std::array<double, kDofCount> &force) {
  const double generalized = -e.sign * (n - e.preload);
  for (std::size_t t = 0; t < e.terms; ++t) {
    force[e.dof[t]] += generalized * e.coefficient[t];
  }
}

bool presses(const MultibodyModel::Element &e, ContactMode mode) {
  return (mode & (ContactMode{1} << e.contact_bit)) != 0;
}

} // namespace

MultibodyModel::MultibodyModel(const config::VehicleParams &params, double mass_kg,
                               double gravity_mps2)
    : p_(params.multibody), length_m_(params.length_m),
      half_wheelbase_m_(params.bogie_half_wheelbase_m),
      guide_preload_N_(params.guide_wheel_preload_N),
      stabilizing_preload_N_(params.stabilizing_wheel_preload_N), gravity_mps2_(gravity_mps2),
      body_mass_kg_(mass_kg - 2.0 * params.multibody.bogie_mass_kg) {
  require(std::isfinite(mass_kg) && p_.bogie_mass_kg > 0.0 && body_mass_kg_ > 0.0,
          "the masses must be > 0 (car body = mass - 2 bogies)");
  require(gravity_mps2 > 0.0, "gravity must be > 0");
  require(p_.body_roll_gyration_radius_m > 0.0 && p_.body_pitch_gyration_radius_m > 0.0 &&
              p_.bogie_roll_gyration_radius_m > 0.0 && p_.bogie_pitch_gyration_radius_m > 0.0,
          "the radii of gyration must be > 0");
  require(p_.bogie_half_spacing_m > half_wheelbase_m_ && half_wheelbase_m_ > 0.0,
          "need bogie_half_spacing_m > bogie_half_wheelbase_m > 0");
  require(p_.l_bz_m > 0.0 && p_.l_fz_m > 0.0, "l_bz and l_fz must be > 0");
  require(p_.secondary_vertical_stiffness_N_per_m > 0.0 &&
              p_.secondary_lateral_stiffness_N_per_m > 0.0 &&
              p_.running_tyre_stiffness_N_per_m > 0.0 && p_.guide_wheel_stiffness_N_per_m > 0.0 &&
              p_.stabilizing_wheel_stiffness_N_per_m > 0.0,
          "the stiffnesses must be > 0");
  require(p_.secondary_vertical_damping_Ns_per_m >= 0.0 &&
              p_.secondary_lateral_damping_Ns_per_m >= 0.0 &&
              p_.running_tyre_damping_Ns_per_m >= 0.0 && p_.guide_wheel_damping_Ns_per_m >= 0.0 &&
              p_.stabilizing_wheel_damping_Ns_per_m >= 0.0,
          "the dampings must be >= 0");
  require(p_.guide_wheels_per_bogie_side >= 1 && p_.stabilizing_wheels_per_bogie_side >= 1,
          "at least one guide and one stabilizing wheel per bogie side");
  require(guide_preload_N_ >= 0.0 && stabilizing_preload_N_ >= 0.0, "preloads must be >= 0");

  const double m_c = body_mass_kg_;
  const double m_b = p_.bogie_mass_kg;
  mass_ = {m_c,
           m_c,
           m_c * p_.body_roll_gyration_radius_m * p_.body_roll_gyration_radius_m,
           m_c * p_.body_pitch_gyration_radius_m * p_.body_pitch_gyration_radius_m,
           m_b,
           m_b,
           m_b * p_.bogie_roll_gyration_radius_m * p_.bogie_roll_gyration_radius_m,
           m_b * p_.bogie_pitch_gyration_radius_m * p_.bogie_pitch_gyration_radius_m,
           m_b,
           m_b,
           m_b * p_.bogie_roll_gyration_radius_m * p_.bogie_roll_gyration_radius_m,
           m_b * p_.bogie_pitch_gyration_radius_m * p_.bogie_pitch_gyration_radius_m};

  // Static loads on level track: each air spring carries W_c / 4, each running tyre
  // (W_c / 2 + W_b) / 4.
  const double body_weight_N = m_c * gravity_mps2_;
  const double bogie_support_N = 0.5 * body_weight_N + m_b * gravity_mps2_; // per bogie
  static_tyre_load_N_ = bogie_support_N / static_cast<double>(kAxles * kSides);

  // Geometric stiffness (second-order terms of the preloaded elements, docs): a
  // preloaded support below a centre of gravity destabilises its roll and pitch, the
  // side wheels' preloads (contacts on the beam faces, 2 b_w apart) stabilise roll.
  const double beam_width_m = 2.0 * p_.beam_half_width_m;
  const double side_preload_moment_N =
      beam_width_m * (p_.guide_wheels_per_bogie_side * guide_preload_N_ +
                      p_.stabilizing_wheels_per_bogie_side * stabilizing_preload_N_);
  geometric_[kBodyRoll] = -p_.l_fz_m * body_weight_N;
  geometric_[kBodyPitch] = -p_.l_fz_m * body_weight_N;
  for (std::size_t b = 0; b < kBogieCount; ++b) {
    const double destabilising =
        -p_.l_bz_m * 0.5 * body_weight_N - p_.bogie_cg_height_m * bogie_support_N;
    geometric_[bogie_dof(b, 2)] = destabilising + side_preload_moment_N;
    geometric_[bogie_dof(b, 3)] = destabilising;
  }
  build_elements();
}

double MultibodyModel::bogie_offset_m(std::size_t bogie) const {
  return 0.5 * length_m_ + (bogie == 0 ? -1.0 : 1.0) * p_.bogie_half_spacing_m;
}

double MultibodyModel::tyre_offset_m(std::size_t tyre) const {
  const std::size_t bogie = tyre / 4;
  const std::size_t axle = (tyre / 2) % 2;
  return bogie_offset_m(bogie) + (axle == 0 ? -1.0 : 1.0) * half_wheelbase_m_;
}

void MultibodyModel::add_body_loads(const MultibodyInputs &inputs,
                                    std::array<double, kDofCount> &force) const {
  // Inertial and gravity loads in each body's track frame, beyond the static ones.
  const std::array<double, kBodyCount> mass = {body_mass_kg_, p_.bogie_mass_kg, p_.bogie_mass_kg};
  const std::array<std::size_t, kBodyCount> lateral = {kBodyLateral, kFrontLateral, kRearLateral};
  for (std::size_t j = 0; j < kBodyCount; ++j) {
    force[lateral[j]] += mass[j] * inputs.lateral_mps2[j];
    force[lateral[j] + 1] -= mass[j] * inputs.vertical_excess_mps2[j];
  }
}

double MultibodyModel::element_force_N(const Element &e, const MultibodyState *y,
                                       const MultibodyInputs &inputs) const {
  double deflection = 0.0;
  double rate = 0.0;
  if (y != nullptr) {
    for (std::size_t t = 0; t < e.terms; ++t) {
      deflection += e.coefficient[t] * (*y)[e.dof[t]];
      rate += e.coefficient[t] * (*y)[kDofCount + e.dof[t]];
    }
    deflection *= e.sign;
    rate *= e.sign;
  }
  if (e.twist_bogie != kNone) {
    deflection += e.twist_coefficient * inputs.twist_rad[static_cast<std::size_t>(e.twist_bogie)];
    rate += e.twist_coefficient * inputs.twist_rate_radps[static_cast<std::size_t>(e.twist_bogie)];
  }
  if (e.road_tyre != kNone) {
    deflection += inputs.road_m[static_cast<std::size_t>(e.road_tyre)];
    rate += inputs.road_rate_mps[static_cast<std::size_t>(e.road_tyre)];
  }
  return e.preload + e.stiffness * deflection + e.damping * rate;
}

void MultibodyModel::accumulate_forces(const MultibodyState &y, const MultibodyInputs &inputs,
                                       std::array<double, kDofCount> &force,
                                       std::array<double, kTyreCount> *tyre_load_N) const {
  force.fill(0.0);
  add_body_loads(inputs, force);
  for (std::size_t i = 0; i < kDofCount; ++i) {
    force[i] -= geometric_[i] * y[i];
  }
  for (const Element &e : elements_) {
    double n = element_force_N(e, &y, inputs);
    if (e.contact) {
      n = std::max(n, 0.0);
    }
    if (e.road_tyre != kNone && tyre_load_N != nullptr) {
      (*tyre_load_N)[static_cast<std::size_t>(e.road_tyre)] = n;
    }
    distribute(e, n, force);
  }
}

void MultibodyModel::build_elements() {
  const config::MultibodyParams &p = p_;
  const double half_wheelbase_m = half_wheelbase_m_;
  std::array<Element, kElementCount> &out = elements_;
  std::size_t n = 0;
  std::size_t contacts = 0;
  const double suspension_height_m = p.bogie_cg_height_m + p.l_bz_m; // h_s above the beam top
  for (std::size_t b = 0; b < kBogieCount; ++b) {
    const double x_b = b == 0 ? p.bogie_half_spacing_m : -p.bogie_half_spacing_m;
    for (std::size_t s = 0; s < kSides; ++s) {
      const double sy = side_sign(s) * p.air_spring_half_spacing_m;
      // Air spring, vertical (Eq. 27): z_c + x_b theta_c - s b_s phi_c - z_b + s b_s phi_b,
      // plus s b_s times the twist (the bogie frame's cant minus the body frame's).
      Element v;
      v.add(kBodyVertical, 1.0);
      v.add(kBodyPitch, x_b);
      v.add(kBodyRoll, -sy);
      v.add(bogie_dof(b, 1), -1.0);
      v.add(bogie_dof(b, 2), sy);
      v.stiffness = p.secondary_vertical_stiffness_N_per_m;
      v.damping = p.secondary_vertical_damping_Ns_per_m;
      v.twist_bogie = static_cast<int>(b);
      v.twist_coefficient = sy;
      out[n++] = v;
      // Air spring, lateral (Eq. 28): y_c - l_fz phi_c - y_b - l_bz phi_b, minus h_s
      // times the twist.
      Element l;
      l.add(kBodyLateral, 1.0);
      l.add(kBodyRoll, -p.l_fz_m);
      l.add(bogie_dof(b, 0), -1.0);
      l.add(bogie_dof(b, 2), -p.l_bz_m);
      l.stiffness = p.secondary_lateral_stiffness_N_per_m;
      l.damping = p.secondary_lateral_damping_Ns_per_m;
      l.twist_bogie = static_cast<int>(b);
      l.twist_coefficient = -suspension_height_m;
      out[n++] = l;
    }
  }
  for (std::size_t b = 0; b < kBogieCount; ++b) {
    for (std::size_t a = 0; a < kAxles; ++a) {
      const double x_a = a == 0 ? half_wheelbase_m : -half_wheelbase_m;
      for (std::size_t s = 0; s < kSides; ++s) {
        // Running tyre: compression = road - (z_b - s b_r phi_b + x_a theta_b).
        Element t;
        t.add(bogie_dof(b, 1), 1.0);
        t.add(bogie_dof(b, 2), -side_sign(s) * p.running_tyre_half_spacing_m);
        t.add(bogie_dof(b, 3), x_a);
        t.sign = -1.0;
        t.stiffness = p.running_tyre_stiffness_N_per_m;
        t.damping = p.running_tyre_damping_Ns_per_m;
        t.preload = static_tyre_load_N_;
        t.contact = true;
        t.contact_bit = contacts++;
        t.road_tyre = static_cast<int>(tyre_index(b, a, s));
        out[n++] = t;
      }
    }
  }
  for (std::size_t b = 0; b < kBogieCount; ++b) {
    struct Row {
      double height_m;
      int count;
      double stiffness;
      double damping;
      double preload;
    };
    const std::array<Row, 2> rows = {
        Row{p.guide_wheel_height_m, p.guide_wheels_per_bogie_side, p.guide_wheel_stiffness_N_per_m,
            p.guide_wheel_damping_Ns_per_m, guide_preload_N_},
        Row{p.stabilizing_wheel_height_m, p.stabilizing_wheels_per_bogie_side,
            p.stabilizing_wheel_stiffness_N_per_m, p.stabilizing_wheel_damping_Ns_per_m,
            stabilizing_preload_N_}};
    for (const Row &row : rows) {
      for (std::size_t s = 0; s < kSides; ++s) {
        // Side wheels: the contact point moves u = y_b + (z_w - H_b) phi_b; the left
        // wheel (on the beam's left face) is compressed by -u, the right one by +u.
        Element w;
        w.add(bogie_dof(b, 0), 1.0);
        w.add(bogie_dof(b, 2), row.height_m - p.bogie_cg_height_m);
        w.sign = -side_sign(s);
        const double count = static_cast<double>(row.count);
        w.stiffness = count * row.stiffness;
        w.damping = count * row.damping;
        w.preload = count * row.preload;
        w.contact = true;
        w.contact_bit = contacts++;
        out[n++] = w;
      }
    }
  }
}

MultibodyState MultibodyModel::derivative(const MultibodyState &y,
                                          const MultibodyInputs &inputs) const {
  std::array<double, kDofCount> force{};
  accumulate_forces(y, inputs, force, nullptr);
  MultibodyState dy{};
  for (std::size_t i = 0; i < kDofCount; ++i) {
    dy[i] = y[kDofCount + i];
    dy[kDofCount + i] = force[i] / mass_[i];
  }
  return dy;
}

MultibodyOutputs MultibodyModel::evaluate(const MultibodyState &y,
                                          const MultibodyInputs &inputs) const {
  std::array<double, kDofCount> force{};
  MultibodyOutputs out;
  accumulate_forces(y, inputs, force, &out.tyre_load_N);
  for (std::size_t i = 0; i < kDofCount; ++i) {
    out.acceleration[i] = force[i] / mass_[i];
  }
  for (std::size_t b = 0; b < kBogieCount; ++b) {
    out.left_load_N[b] =
        out.tyre_load_N[tyre_index(b, 0, 0)] + out.tyre_load_N[tyre_index(b, 1, 0)];
    out.right_load_N[b] =
        out.tyre_load_N[tyre_index(b, 0, 1)] + out.tyre_load_N[tyre_index(b, 1, 1)];
    const double total = out.left_load_N[b] + out.right_load_N[b];
    out.overturning[b] =
        total > 0.0 ? std::abs(out.right_load_N[b] - out.left_load_N[b]) / total : 1.0;
  }
  out.governing_bogie = out.overturning[1] > out.overturning[0] ? 1 : 0;
  out.overturning_coefficient = out.overturning[out.governing_bogie];
  const double vertical_specific_mps2 = gravity_mps2_ + inputs.vertical_excess_mps2[0];
  out.body_roll_rad = y[kBodyRoll];
  out.body_lateral_acceleration_mps2 = out.acceleration[kBodyLateral] - inputs.lateral_mps2[0] -
                                       vertical_specific_mps2 * y[kBodyRoll];
  out.body_vertical_acceleration_mps2 =
      out.acceleration[kBodyVertical] + inputs.vertical_excess_mps2[0];
  return out;
}

DofMatrix MultibodyModel::mass_matrix() const {
  DofMatrix m = DofMatrix::Zero();
  for (std::size_t i = 0; i < kDofCount; ++i) {
    m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)) = mass_[i];
  }
  return m;
}

DofVector MultibodyModel::mode_load(ContactMode mode, const MultibodyInputs &inputs) const {
  std::array<double, kDofCount> force{};
  add_body_loads(inputs, force);
  for (const Element &e : elements_) {
    distribute(e, e.contact && !presses(e, mode) ? 0.0 : element_force_N(e, nullptr, inputs),
               force);
  }
  return Eigen::Map<const DofVector>(force.data());
}

ContactMode MultibodyModel::contact_mode(const MultibodyState &y,
                                         const MultibodyInputs &inputs) const {
  ContactMode mode = 0;
  for (const Element &e : elements_) {
    if (e.contact && element_force_N(e, &y, inputs) > 0.0) {
      mode |= ContactMode{1} << e.contact_bit;
    }
  }
  return mode;
}

DofMatrix MultibodyModel::assemble(bool damping, ContactMode mode) const {
  DofMatrix k = DofMatrix::Zero();
  for (const auto &e : elements_) {
    if (e.contact && !presses(e, mode)) {
      continue;
    }
    const double value = damping ? e.damping : e.stiffness;
    for (std::size_t r = 0; r < e.terms; ++r) {
      for (std::size_t c = 0; c < e.terms; ++c) {
        k(static_cast<Eigen::Index>(e.dof[r]), static_cast<Eigen::Index>(e.dof[c])) +=
            value * e.coefficient[r] * e.coefficient[c];
      }
    }
  }
  return k;
}

DofMatrix MultibodyModel::stiffness_matrix(ContactMode mode) const {
  DofMatrix k = assemble(false, mode);
  for (std::size_t i = 0; i < kDofCount; ++i) {
    k(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)) += geometric_[i];
  }
  return k;
}

DofMatrix MultibodyModel::damping_matrix(ContactMode mode) const {
  return assemble(true, mode);
}

} // namespace ifom::plant
