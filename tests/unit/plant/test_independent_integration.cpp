// An independent check of the longitudinal plant: the equations as docs/equations.md
// writes them ("Longitudinal dynamics", Eq. 13-19 with the traction characteristic and
// the service brake's idle time), integrated here with a classical fourth-order
// Runge-Kutta method at 1 ms, written in this test and sharing no code with the plant,
// from a recorded command sequence: the traction and service brake commands the VOBC of
// V3 (8000 kg) sent in the reference run (three_vehicle_ifom, 0-60 s, every 10 ms:
// starting, the power-limited climb, the braking for the 70 km/h curve and the
// acceleration after it). Both run on one hand-made track with every term of the
// moving resistance present and constant: +0.5 % grade and a 2000 m curve with 0.02 rad
// superelevation over the whole stretch, still air. The plant's speed must agree within
// 0.5 % at every period.
#include "ifom/common/csv.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "ifom/plant/plant.hpp"
#include "source_dir.hpp"
#include "test_params.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace ifom::plant {
namespace {

using ifom::test::kSource;
using test::kPeriod_s;
constexpr double kGrade = 0.005;
constexpr double kRadius_m = 2000.0;
constexpr double kSuperelevation_rad = 0.02;
constexpr double kLoad_kg = 8000.0;

struct Command {
  double traction_N{};
  double brake_N{};
};

// time_s,cmd_traction_N,cmd_brake_N (tests/unit/plant/data).
std::vector<Command> recorded_commands() {
  std::vector<Command> commands;
  for (const auto &row : csv::read(kSource / "tests/unit/plant/data/reference_run_V3_commands.csv",
                                   {"time_s", "cmd_traction_N", "cmd_brake_N"})) {
    commands.push_back({std::stod(row.fields[1]), std::stod(row.fields[2])});
  }
  return commands;
}

config::Line test_line() {
  config::Line line;
  line.id = "check";
  line.main_track_id = "main";
  line.length_m = 10000.0;
  line.line_speed_limit_mps = 22.0;
  line.gradients = {{0.0, 10000.0, kGrade}};
  line.curves = {{0.0, 10000.0, kRadius_m, kSuperelevation_rad, 0.0, 1}};
  line.tracks = {{"main", config::TrackKind::main, 10000.0, ""}};
  return line;
}

// The documented model, written out again: dv/dt = (F_t - F_b - R(v)) / (delta M).
class DocumentedModel {
public:
  DocumentedModel(const config::VehicleParams &p, double mass_kg, const config::Environment &env)
      : p_(p), m_(mass_kg), env_(env) {}

  double acceleration_mps2(double v, double traction_demand_N, double brake_N) const {
    const double g = env_.gravity_mps2;
    // Traction: the demand within F_max up to the base speed, P_max / v above it.
    const double limit_N = v <= p_.max_traction_power_W / p_.max_traction_force_N
                               ? p_.max_traction_force_N
                               : p_.max_traction_power_W / v;
    const double traction_N = std::clamp(traction_demand_N, 0.0, limit_N);
    // Eq. 13: (M g + n_s F_spre + n_w F_wpre) f; the wheels per bogie side of the
    // multibody block, two bogies, two sides (docs/equations.md, "Wheel counts").
    const int n_s = 2 * 2 * p_.multibody.guide_wheels_per_bogie_side;
    const int n_w = 2 * 2 * p_.multibody.stabilizing_wheels_per_bogie_side;
    const double rolling_N =
        (m_ * g + n_s * p_.guide_wheel_preload_N + n_w * p_.stabilizing_wheel_preload_N) *
        p_.rolling_coefficient;
    // Eq. 14: C_D A rho v^2 / 2 (still air).
    const double air_N =
        0.5 * p_.drag_coefficient * p_.frontal_area_m2 * env_.air_density_kgpm3 * v * std::abs(v);
    // Eq. 15: M g S.
    const double grade_N = m_ * g * kGrade;
    // Eq. 16: k_alpha alpha^2, alpha = half wheelbase / r.
    const double alpha_rad = p_.bogie_half_wheelbase_m / kRadius_m;
    const double curve_running_N = p_.cornering_stiffness_N_per_rad * alpha_rad * alpha_rad;
    // Eq. 17: |M v^2 / r cos(theta) - M g sin(theta)| f.
    const double curve_horizontal_N =
        std::abs(m_ * v * v / kRadius_m * std::cos(kSuperelevation_rad) -
                 m_ * g * std::sin(kSuperelevation_rad)) *
        p_.rolling_coefficient;
    const double resistance_N = rolling_N + air_N + grade_N + curve_running_N + curve_horizontal_N;
    // Eq. 19: the rotating-mass factor multiplies the acceleration.
    return (traction_N - brake_N - resistance_N) / (p_.rotating_mass_factor * m_);
  }

private:
  config::VehicleParams p_;
  double m_;
  config::Environment env_;
};

TEST(IndependentIntegration, PlantSpeedAgreesWithRungeKuttaOfTheDocumentedEquations) {
  const config::VehicleParams params =
      config::load_vehicle_params(kSource / "data/vehicles/straddle_short.yaml");
  const config::Environment env{};
  const config::Line line = test_line();
  const std::vector<Command> commands = recorded_commands();
  ASSERT_EQ(commands.size(), 6000U);
  const double mass_kg = params.empty_mass_kg + kLoad_kg;
  LongitudinalPlant plant(params, kLoad_kg, line, env, 200.0);
  const DocumentedModel model(params, mass_kg, env);
  // The service brake limit at this mass: the rate on delta M, capped by the equipment.
  const double brake_limit_N =
      std::min(params.rotating_mass_factor * mass_kg * params.service_brake_deceleration_mps2,
               params.service_brake_max_force_N.value_or(1e300));

  double v_mps = 0.0;
  double brake_requested_s = -1.0; // since the service brake was applied from release [s]
  constexpr int kSubsteps = 10;    // 1 ms
  const double h_s = kPeriod_s / kSubsteps;
  double worst = 0.0;
  double top_mps = 0.0;
  for (std::size_t k = 0; k < commands.size(); ++k) {
    const Command &c = commands[k];
    plant.step({c.traction_N, c.brake_N, false}, kPeriod_s);
    // The brake acts once it has been requested for its idle time (0.3 s), released at 0.
    const double brake_demand_N = std::clamp(c.brake_N, 0.0, brake_limit_N);
    for (int s = 0; s < kSubsteps; ++s) {
      if (brake_demand_N > 0.0) {
        brake_requested_s = brake_requested_s < 0.0 ? 0.0 : brake_requested_s + h_s;
      } else {
        brake_requested_s = -1.0;
      }
      const double brake_N =
          brake_requested_s + 1e-12 >= params.service_brake_idle_time_s ? brake_demand_N : 0.0;
      const auto f = [&](double v) { return model.acceleration_mps2(v, c.traction_N, brake_N); };
      if (v_mps <= 0.0 && f(0.0) <= 0.0) {
        v_mps = 0.0; // standstill: the forces cannot start it
        continue;
      }
      const double k1 = f(v_mps);
      const double k2 = f(v_mps + 0.5 * h_s * k1);
      const double k3 = f(v_mps + 0.5 * h_s * k2);
      const double k4 = f(v_mps + h_s * k3);
      v_mps = std::max(0.0, v_mps + h_s * (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0);
    }
    top_mps = std::max(top_mps, v_mps);
    const double plant_mps = plant.state().speed_mps;
    if (v_mps > 1.0) {
      worst = std::max(worst, std::abs(plant_mps - v_mps) / v_mps);
    } else {
      EXPECT_NEAR(plant_mps, v_mps, 0.005) << "at step " << k; // 0.5 % of 1 m/s
    }
  }
  EXPECT_GT(top_mps, 15.0); // the sequence reaches the power-limited range
  EXPECT_LT(worst, 0.005);
  std::cout << "  largest relative speed difference " << worst << " (top speed " << top_mps
            << " m/s)\n";
}

} // namespace
} // namespace ifom::plant
