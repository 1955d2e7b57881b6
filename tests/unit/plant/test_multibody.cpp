// The multibody model (12 DOF, docs/equations.md "Multibody model") against
// independent results: the eigen-frequencies of its mass and stiffness matrices, the
// quasi-static balance of a steady curve, the running surface shared by all vehicles,
// and a drive over the reference line on the reference leader's speed curve.
#include "ifom/common/line_geometry.hpp"
#include "ifom/common/resistance.hpp"
#include "ifom/common/scenario_loader.hpp"
#include "ifom/plant/multibody_integrator.hpp"
#include "ifom/plant/multibody_plant.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace ifom::plant {
namespace {

constexpr double kGravity_mps2 = 9.81;
constexpr double kFullLoad_kg = 8000.0;
constexpr std::uint64_t kPlantSeed = 3;

config::VehicleParams reference_vehicle() {
  return config::load_vehicle_params(std::string(IFOM_SOURCE_DIR) +
                                     "/data/vehicles/straddle_short.yaml");
}

config::Environment environment() {
  config::Environment env;
  env.gravity_mps2 = kGravity_mps2;
  return env;
}

// A running surface with a negligible roughness (G_d(n0) 1e-24 m^3, amplitudes of
// order 1e-12 m): the "smooth" beam of the validation cases.
RoughnessParams smooth() {
  RoughnessParams r;
  r.psd_at_n0_m3 = 1e-24;
  return r;
}

config::Line straight_line() {
  config::Line line;
  line.id = "straight";
  line.main_track_id = "main";
  line.length_m = 5000.0;
  line.line_speed_limit_mps = 22.0;
  return line;
}

// One long left curve: R 300 m, 0.08 rad, 40 m transitions, body 500..1500 m.
constexpr double kCurveRadius_m = 300.0;
constexpr double kCurveCant_rad = 0.08;
config::Line curve_line() {
  config::Line line = straight_line();
  config::Curve c;
  c.start_m = 400.0;
  c.end_m = 1600.0;
  c.radius_m = kCurveRadius_m;
  c.superelevation_rad = kCurveCant_rad;
  c.transition_m = 40.0;
  c.direction = 1;
  line.curves.push_back(c);
  return line;
}

// ------------------------------------------------------------------ free vibration

// Each mode of the undamped model, released from its mode shape, vibrates at the
// natural frequency of the generalized eigenproblem K v = w^2 M v (the plant's stepper,
// exact for the linear model between contact changes). The integrated
// modal coordinate eta = v^T M q is a cosine; its frequency is taken from the mean
// spacing of its zero crossings (linear interpolation between samples) over the
// whole run.
TEST(MultibodyModel, FreeVibrationMatchesEigenFrequencies) {
  config::VehicleParams params = reference_vehicle();
  config::MultibodyParams &m = params.multibody;
  m.secondary_vertical_damping_Ns_per_m = 0.0;
  m.secondary_lateral_damping_Ns_per_m = 0.0;
  m.running_tyre_damping_Ns_per_m = 0.0;
  m.guide_wheel_damping_Ns_per_m = 0.0;
  m.stabilizing_wheel_damping_Ns_per_m = 0.0;
  const double mass_kg = params.empty_mass_kg + kFullLoad_kg;
  const MultibodyModel model(params, mass_kg, kGravity_mps2);
  const LineGeometry geometry(straight_line());
  RunningSurface surface(smooth(), kPlantSeed);
  MultibodyExcitation excitation(model, geometry, surface);
  const double position_m = 1000.0;

  const Eigen::GeneralizedSelfAdjointEigenSolver<DofMatrix> eigen(model.stiffness_matrix(),
                                                                  model.mass_matrix());
  ASSERT_EQ(eigen.info(), Eigen::Success);
  const DofMatrix mass = model.mass_matrix();
  for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(kDofCount); ++k) {
    const double lambda = eigen.eigenvalues()(k);
    ASSERT_GT(lambda, 0.0) << "mode " << k << " is not stable";
    const double expected_hz = std::sqrt(lambda) / (2.0 * std::numbers::pi);
    Eigen::Matrix<double, kDofCount, 1> shape = eigen.eigenvectors().col(k);
    shape *= 1e-3 / shape.cwiseAbs().maxCoeff(); // 1 mm or 1 mrad: every wheel in contact
    MultibodyState y{};
    for (std::size_t i = 0; i < kDofCount; ++i) {
      y[i] = shape(static_cast<Eigen::Index>(i));
    }
    const double period_s = 1.0 / expected_hz;
    const double sample_s = period_s / 64.0;
    const int cycles = 10;
    const int samples = cycles * 64;
    MultibodyStepper stepper(model);
    double t = 0.0;
    double previous = shape.dot(mass * shape);
    std::vector<double> crossings;
    for (int n = 0; n < samples; ++n) {
      excitation.set_period(t, t + sample_s, position_m, 0.0, position_m, 0.0);
      stepper.advance(excitation, t, y, t + sample_s);
      t += sample_s;
      double eta = 0.0;
      for (std::size_t i = 0; i < kDofCount; ++i) {
        const auto r = static_cast<Eigen::Index>(i);
        eta += shape(r) * mass(r, r) * y[i];
      }
      if ((previous > 0.0) != (eta > 0.0)) {
        crossings.push_back(t - sample_s * eta / (eta - previous));
      }
      previous = eta;
    }
    ASSERT_GE(crossings.size(), 2u * cycles - 1);
    const double half_period_s =
        (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
    const double obtained_hz = 1.0 / (2.0 * half_period_s);
    std::printf("mode %2ld: eigen %8.4f Hz, integrated %8.4f Hz (%+.3f %%)\n", static_cast<long>(k),
                expected_hz, obtained_hz, 100.0 * (obtained_hz / expected_hz - 1.0));
    EXPECT_NEAR(obtained_hz, expected_hz, 0.02 * expected_hz) << "mode " << k;
  }
}

// The stiffness and damping matrices are the Jacobians of the generalized forces
// (every wheel in contact) with respect to q and dq/dt: central differences of the
// derivative reproduce -M^-1 K and -M^-1 C column by column.
TEST(MultibodyModel, StiffnessMatrixIsTheJacobianOfTheForces) {
  const config::VehicleParams params = reference_vehicle();
  const MultibodyModel model(params, params.empty_mass_kg + kFullLoad_kg, kGravity_mps2);
  const DofMatrix m = model.mass_matrix();
  const MultibodyInputs inputs;
  const double h = 1e-6;
  for (const std::size_t offset : {std::size_t{0}, std::size_t{kDofCount}}) {
    const DofMatrix k = offset == 0 ? model.stiffness_matrix() : model.damping_matrix();
    for (std::size_t j = 0; j < kDofCount; ++j) {
      MultibodyState plus{};
      MultibodyState minus{};
      plus[offset + j] = h;
      minus[offset + j] = -h;
      const MultibodyState dp = model.derivative(plus, inputs);
      const MultibodyState dm = model.derivative(minus, inputs);
      for (std::size_t i = 0; i < kDofCount; ++i) {
        const auto r = static_cast<Eigen::Index>(i);
        const auto c = static_cast<Eigen::Index>(j);
        const double jacobian = (dp[kDofCount + i] - dm[kDofCount + i]) / (2.0 * h);
        EXPECT_NEAR(jacobian * m(r, r), -k(r, c), 1e-6 * k.cwiseAbs().maxCoeff())
            << offset << ": " << i << "," << j;
      }
    }
  }
}

// One entry of the vehicle file gives the side wheels to both models (docs/equations.md,
// "Wheel counts"): one more guide wheel per bogie side adds 4 guide wheels to Eq. 13
// (4 F_spre f of rolling resistance) and one wheel to each of the four guide rows of
// the multibody model (2 k_w to each bogie's lateral stiffness, both faces pressing).
TEST(MultibodyModel, WheelCountsFeedEq13AndTheSideWheelRows) {
  const config::VehicleParams params = reference_vehicle();
  EXPECT_EQ(vehicle::guide_wheel_count(params), 8);
  EXPECT_EQ(vehicle::stabilizing_wheel_count(params), 4);
  config::VehicleParams more = params;
  ++more.multibody.guide_wheels_per_bogie_side;
  const double mass_kg = params.empty_mass_kg;
  EXPECT_NEAR(vehicle::rolling_resistance_N(more, mass_kg, kGravity_mps2) -
                  vehicle::rolling_resistance_N(params, mass_kg, kGravity_mps2),
              4.0 * params.guide_wheel_preload_N * params.rolling_coefficient, 1e-9);
  const DofMatrix k = MultibodyModel(params, mass_kg, kGravity_mps2).stiffness_matrix();
  const DofMatrix k_more = MultibodyModel(more, mass_kg, kGravity_mps2).stiffness_matrix();
  for (const std::size_t lateral : {std::size_t{kFrontLateral}, std::size_t{kRearLateral}}) {
    const auto i = static_cast<Eigen::Index>(lateral);
    EXPECT_NEAR(k_more(i, i) - k(i, i), 2.0 * params.multibody.guide_wheel_stiffness_N_per_m,
                1e-6 * k(i, i));
  }
}

// Within a contact mode the forces are linear: for a state where some contacts have
// lifted (a large bogie roll and sway, a large road input), the derivative equals
// M^-1 (g_m - K_m q - C_m dq/dt) with m the state's own mode.
TEST(MultibodyModel, ModeMatricesReproduceTheForcesWithLiftedContacts) {
  const config::VehicleParams params = reference_vehicle();
  const MultibodyModel model(params, params.empty_mass_kg + kFullLoad_kg, kGravity_mps2);
  MultibodyInputs inputs;
  inputs.lateral_mps2 = {0.8, 0.9, 0.7};
  inputs.vertical_excess_mps2 = {0.05, 0.04, 0.06};
  inputs.twist_rad = {0.002, -0.002};
  inputs.twist_rate_radps = {0.01, -0.01};
  inputs.road_m[tyre_index(1, 0, 1)] = -0.05;
  inputs.road_rate_mps[tyre_index(0, 1, 0)] = 0.3;
  MultibodyState y{};
  y[kFrontLateral] = 0.02;
  y[kFrontRoll] = 0.01;
  y[kRearLateral] = -0.015;
  y[kBodyRoll] = 0.02;
  y[kDofCount + kFrontLateral] = 0.05;
  y[kDofCount + kRearVertical] = -0.02;
  const ContactMode mode = model.contact_mode(y, inputs);
  ASSERT_NE(mode, kAllInContact);
  const MultibodyState dy = model.derivative(y, inputs);
  const Eigen::Map<const DofVector> q(y.data());
  const Eigen::Map<const DofVector> qdot(y.data() + kDofCount);
  const DofVector linear = model.mass_matrix().inverse() *
                           (model.mode_load(mode, inputs) - model.stiffness_matrix(mode) * q -
                            model.damping_matrix(mode) * qdot);
  for (std::size_t i = 0; i < kDofCount; ++i) {
    EXPECT_NEAR(dy[kDofCount + i], linear(static_cast<Eigen::Index>(i)),
                1e-9 * (1.0 + std::abs(linear(static_cast<Eigen::Index>(i)))))
        << "dof " << i;
  }
}

// ------------------------------------------------------------------ steady curving

// The hand calculation of a steady curve (uniform curvature k and cant e, constant
// speed v), from the free bodies of one half vehicle (half the car body, m_h, on one
// bogie, m_b); both bogies are alike, pitch and the vertical/lateral coupling vanish.
// In the canted frame the loads per unit mass are
//   a_y = g sin e - v^2 k cos e        (lateral, + to the inside of a left curve)
//   a_z = g cos e + v^2 k sin e        (vertical)
// Unknowns y_c, phi_c (body), y_b, phi_b (bogie). With d = y_c - l_fz phi_c - y_b -
// l_bz phi_b the lateral deflection of the 2 air springs (Eq. 28), u_w = y_b +
// (h_w - H_b) phi_b the side-wheel rows' deflection (n_w wheels per side, stiffness
// k_w each, 2 sides), W_h = m_h a_z and W_b = m_b a_z the vertical loads:
//   body lateral:  2 k_ay d = m_h a_y
//   body roll:     l_fz 2 k_ay d - 2 k_az b_s^2 (phi_c - phi_b) + l_fz W_h phi_c = 0
//   bogie lateral: m_b a_y + 2 k_ay d - sum_w 2 n_w k_w u_w = 0   (both sides in contact)
//   bogie roll:    l_bz 2 k_ay d + 2 k_az b_s^2 (phi_c - phi_b) - 4 k_t b_r^2 phi_b
//                  - sum_w (h_w - H_b) 2 n_w k_w u_w
//                  + (l_bz W_h + H_b (W_h + W_b) - 2 b_w sum_w n_w F_w) phi_b = 0
// (the last line: a vertical load above or below a rolled body's centre of gravity,
// and the side wheels' preloads F_w on the beam faces 2 b_w apart). The 4 running
// tyres then carry P = (W_h + W_b) / 4 +/- k_t b_r phi_b, left +; per bogie side the
// load is twice that, and D = k_t b_r |phi_b| / ((W_h + W_b) / 4).
struct HandCurve {
  double left_N;  // per bogie, both axles
  double right_N; // per bogie, both axles
  double overturning;
};

HandCurve hand_curve(const config::VehicleParams &params, double mass_kg, double speed_mps,
                     double curvature_per_m, double cant_rad) {
  const config::MultibodyParams &p = params.multibody;
  const double g = kGravity_mps2;
  const double m_h = 0.5 * (mass_kg - 2.0 * p.bogie_mass_kg);
  const double m_b = p.bogie_mass_kg;
  const double v2k = speed_mps * speed_mps * curvature_per_m;
  const double a_y = g * std::sin(cant_rad) - v2k * std::cos(cant_rad);
  const double a_z = g * std::cos(cant_rad) + v2k * std::sin(cant_rad);
  const double w_h = m_h * a_z;
  const double w_b = m_b * a_z;
  const double k_ay2 = 2.0 * p.secondary_lateral_stiffness_N_per_m;
  const double k_roll_s =
      2.0 * p.secondary_vertical_stiffness_N_per_m * std::pow(p.air_spring_half_spacing_m, 2);
  const double k_roll_t =
      4.0 * p.running_tyre_stiffness_N_per_m * std::pow(p.running_tyre_half_spacing_m, 2);
  const double e_g = p.guide_wheel_height_m - p.bogie_cg_height_m;
  const double e_s = p.stabilizing_wheel_height_m - p.bogie_cg_height_m;
  const double preload_moment =
      2.0 * p.beam_half_width_m *
      (p.guide_wheels_per_bogie_side * params.guide_wheel_preload_N +
       p.stabilizing_wheels_per_bogie_side * params.stabilizing_wheel_preload_N);
  // The side-wheel rows: per side n_w wheels of stiffness k_w and preload F_w. With both
  // sides on the beam a row pushes the bogie by -2 n k u; when u > F / k the left wheels
  // lift off and the row pushes -n (F + k u), when u < -F / k the right ones lift and
  // it pushes n (F - k u). Solved with both sides in contact, then again with the
  // contacts the solution shows, until they agree.
  struct Row {
    double lever_m; // h_w - H_b
    double count;
    double stiffness;
    double preload;
    int lifted{0}; // 0 both in contact, +1 left lifted, -1 right lifted
  };
  std::array<Row, 2> rows = {Row{e_g, static_cast<double>(p.guide_wheels_per_bogie_side),
                                 p.guide_wheel_stiffness_N_per_m, params.guide_wheel_preload_N},
                             Row{e_s, static_cast<double>(p.stabilizing_wheels_per_bogie_side),
                                 p.stabilizing_wheel_stiffness_N_per_m,
                                 params.stabilizing_wheel_preload_N}};
  Eigen::Vector4d x = Eigen::Vector4d::Zero();
  for (int iteration = 0; iteration < 4; ++iteration) {
    double k_row = 0.0;    // sum of the rows' stiffness [N/m]
    double k_row_e = 0.0;  // sum stiffness * lever [N]
    double k_row_ee = 0.0; // sum stiffness * lever^2 [N m]
    double f_row = 0.0;    // sum of the constant forces (lifted rows) [N]
    double f_row_e = 0.0;  // their moments [N m]
    for (const Row &r : rows) {
      const double k = (r.lifted == 0 ? 2.0 : 1.0) * r.count * r.stiffness;
      const double f = -r.lifted * r.count * r.preload;
      k_row += k;
      k_row_e += k * r.lever_m;
      k_row_ee += k * r.lever_m * r.lever_m;
      f_row += f;
      f_row_e += f * r.lever_m;
    }
    // Rows: the four balances above; columns y_c, phi_c, y_b, phi_b.
    Eigen::Matrix4d a;
    Eigen::Vector4d b;
    const Eigen::RowVector4d d(1.0, -p.l_fz_m, -1.0, -p.l_bz_m); // d as a row
    a.row(0) = k_ay2 * d;
    b(0) = m_h * a_y;
    a.row(1) =
        p.l_fz_m * k_ay2 * d + Eigen::RowVector4d(0.0, -k_roll_s + p.l_fz_m * w_h, 0.0, k_roll_s);
    b(1) = 0.0;
    a.row(2) = k_ay2 * d - Eigen::RowVector4d(0.0, 0.0, k_row, k_row_e);
    b(2) = -m_b * a_y - f_row;
    a.row(3) = p.l_bz_m * k_ay2 * d +
               Eigen::RowVector4d(0.0, k_roll_s, -k_row_e,
                                  -k_roll_s - k_roll_t - k_row_ee + p.l_bz_m * w_h +
                                      p.bogie_cg_height_m * (w_h + w_b) - preload_moment);
    b(3) = -f_row_e;
    x = a.colPivHouseholderQr().solve(b);
    bool changed = false;
    for (Row &r : rows) {
      const double u = x(2) + r.lever_m * x(3);
      const int lifted = u > r.preload / r.stiffness ? 1 : (u < -r.preload / r.stiffness ? -1 : 0);
      changed = changed || lifted != r.lifted;
      r.lifted = lifted;
    }
    if (!changed) {
      break;
    }
  }
  const double tyre_N = 0.25 * (w_h + w_b);
  const double change_N = p.running_tyre_stiffness_N_per_m * p.running_tyre_half_spacing_m * x(3);
  HandCurve out;
  out.left_N = 2.0 * (tyre_N + change_N);
  out.right_N = 2.0 * (tyre_N - change_N);
  out.overturning = std::abs(change_N) / tyre_N;
  return out;
}

// Passengers board a standing vehicle: with the new mass the running tyres carry the
// new weight (level straight track: the sum of the wheel loads of both bogies is M g)
// once the car body has settled; before, the old one.
TEST(Multibody, ANewMassSettlesToItsWeightOnTheTyres) {
  const config::VehicleParams params = reference_vehicle();
  config::Line line = straight_line();
  line.running_surface = smooth();
  const double start_m = 200.0;
  const double empty_kg = params.empty_mass_kg;
  MultibodyPlant plant(params, empty_kg, line, environment(), kPlantSeed, start_m);
  const auto weight_N = [&plant] {
    const MultibodyOutputs &out = plant.outputs();
    return out.left_load_N[0] + out.right_load_N[0] + out.left_load_N[1] + out.right_load_N[1];
  };
  EXPECT_NEAR(weight_N(), empty_kg * kGravity_mps2, 1e-3 * empty_kg * kGravity_mps2);
  const double loaded_kg = empty_kg + kFullLoad_kg;
  plant.set_mass_kg(loaded_kg);
  for (int i = 0; i < 300; ++i) { // 3 s standing
    plant.step(start_m, 0.0, start_m, 0.0, 0.01);
  }
  EXPECT_NEAR(weight_N(), loaded_kg * kGravity_mps2, 1e-3 * loaded_kg * kGravity_mps2);
}

// Runs the vehicle at constant speed from the straight into the curve until its
// centre is at 1000 m (500 m into the full curve: the entry transient has decayed).
MultibodyOutputs steady_curve(const config::VehicleParams &params, double mass_kg,
                              double speed_mps) {
  const double start_m = 200.0;
  const double end_m = 1000.0 + 0.5 * params.length_m;
  const double period_s = 0.01;
  config::Line line = curve_line();
  line.running_surface = smooth();
  MultibodyPlant plant(params, mass_kg, line, environment(), kPlantSeed, start_m);
  double x = start_m;
  while (x < end_m) {
    plant.step(x, speed_mps, x + speed_mps * period_s, speed_mps, period_s);
    x += speed_mps * period_s;
  }
  return plant.outputs();
}

// Tolerance: 0.5 % of the load per side, 1 % of D. The hand balance and the model
// share the physics but not the arithmetic; they differ by the gravity stiffness,
// which the model takes from the level-track static loads (W = m g) and the hand
// balance from the actual vertical loads on the curve (m a_z, 0.7 % more at 19 m/s):
// up to 0.1 % in the loads per side, which D, a small difference of two large loads,
// turns into up to 0.5 %. The rest (integration at rtol 1e-6, the decayed entry
// transient) is far smaller. The cases include lifted side wheels (full load: the
// stabilizing wheel on one side leaves the beam).
TEST(MultibodyModel, SteadyCurvingMatchesQuasiStaticBalance) {
  const config::VehicleParams params = reference_vehicle();
  for (const double load_kg : {1500.0, kFullLoad_kg}) {
    const double mass_kg = params.empty_mass_kg + load_kg;
    for (const double speed_mps : {12.0, 19.0}) {
      const MultibodyOutputs out = steady_curve(params, mass_kg, speed_mps);
      const HandCurve hand =
          hand_curve(params, mass_kg, speed_mps, 1.0 / kCurveRadius_m, kCurveCant_rad);
      std::printf("load %5.0f kg, %4.1f m/s: D hand %.5f model %.5f / %.5f; left %.0f/%.0f N, "
                  "right %.0f/%.0f N\n",
                  load_kg, speed_mps, hand.overturning, out.overturning[0], out.overturning[1],
                  hand.left_N, out.left_load_N[0], hand.right_N, out.right_load_N[0]);
      for (std::size_t b = 0; b < kBogieCount; ++b) {
        EXPECT_NEAR(out.left_load_N[b], hand.left_N, 0.005 * hand.left_N);
        EXPECT_NEAR(out.right_load_N[b], hand.right_N, 0.005 * hand.right_N);
        EXPECT_NEAR(out.overturning[b], hand.overturning, 0.01 * hand.overturning);
      }
      EXPECT_DOUBLE_EQ(out.overturning_coefficient,
                       std::max(out.overturning[0], out.overturning[1]));
      // Above the balance speed (v^2 / R > g tan e: 12 and 19 m/s > 15.3 m/s at R 300 m,
      // 0.08 rad) the outer (right) side of a left curve is the load-increase side.
      const double balance_mps =
          std::sqrt(kGravity_mps2 * std::tan(kCurveCant_rad) * kCurveRadius_m);
      if (speed_mps > balance_mps) {
        EXPECT_GT(out.right_load_N[0], out.left_load_N[0]);
      } else {
        EXPECT_LT(out.right_load_N[0], out.left_load_N[0]);
      }
    }
  }
}

// At the balance speed the superelevation compensates the centrifugal force exactly:
// a_y = 0, no roll, equal loads, and the vertical load is m g / cos(e).
TEST(MultibodyModel, BalanceSpeedGivesEqualWheelLoads) {
  const config::VehicleParams params = reference_vehicle();
  const double mass_kg = params.empty_mass_kg + kFullLoad_kg;
  const double speed_mps = std::sqrt(kGravity_mps2 * std::tan(kCurveCant_rad) * kCurveRadius_m);
  const MultibodyOutputs out = steady_curve(params, mass_kg, speed_mps);
  const double total_N =
      out.left_load_N[0] + out.right_load_N[0] + out.left_load_N[1] + out.right_load_N[1];
  EXPECT_NEAR(total_N, mass_kg * kGravity_mps2 / std::cos(kCurveCant_rad), 1e-4 * total_N);
  EXPECT_LT(out.overturning_coefficient, 1e-4);
  EXPECT_LT(std::abs(out.body_lateral_acceleration_mps2), 1e-3);
}

// ------------------------------------------------------------------ running surface

// The surface the plant uses is a function of the place and the run's seed only:
// two vehicles (different loads, arriving from different places) see the same
// elevation under their tyres when they stand at the same place; another seed gives
// another surface. The grid interpolation stays within 0.5 % of sigma (3.8 mm) of the
// exact harmonic sum.
TEST(RunningSurface, SameSurfaceForEveryVehicleAtTheSamePlace) {
  const config::VehicleParams params = reference_vehicle();
  const double period_s = 0.01;
  const double speed_mps = 10.0;
  const double meet_m = 600.0;
  MultibodyPlant first(params, params.empty_mass_kg, straight_line(), environment(), kPlantSeed,
                       300.0);
  MultibodyPlant second(params, params.empty_mass_kg + kFullLoad_kg, straight_line(), environment(),
                        kPlantSeed, 500.0);
  for (MultibodyPlant *plant : {&first, &second}) {
    double x = plant == &first ? 300.0 : 500.0;
    while (x < meet_m - 1e-9) {
      const double next = std::min(x + speed_mps * period_s, meet_m);
      plant->step(x, speed_mps, next, speed_mps, period_s);
      x = next;
    }
  }
  for (std::size_t t = 0; t < kTyreCount; ++t) {
    EXPECT_EQ(first.inputs().road_m[t], second.inputs().road_m[t]) << "tyre " << t;
  }
  EXPECT_NE(first.inputs().road_m[0], first.inputs().road_m[1]); // left and right lines

  MultibodyPlant other_seed(params, params.empty_mass_kg, straight_line(), environment(),
                            kPlantSeed + 1, meet_m);
  EXPECT_NE(other_seed.inputs().road_m[0], first.inputs().road_m[0]);

  RunningSurface surface(RoughnessParams{}, kPlantSeed);
  const RoughnessProfile exact(RoughnessParams{}, kPlantSeed, WheelLine::right);
  const double sigma_m = 3.8e-3;
  surface.cover(1000.0, 1100.0);
  const long blocks = surface.blocks_computed();
  EXPECT_EQ(blocks, 2 * 8); // 2 lines x blocks 78..85 of 512 samples (12.8 m), stencil included
  surface.cover(1010.0, 1090.0); // inside: nothing computed again
  EXPECT_EQ(surface.blocks_computed(), blocks);
  for (double x = 1000.0; x <= 1100.0; x += 0.0137) {
    EXPECT_NEAR(surface.sample(WheelLine::right, x).elevation_m, exact.elevation_m(x),
                0.005 * sigma_m);
  }
  EXPECT_THROW((void)surface.sample(WheelLine::left, 2000.0), std::out_of_range);
}

// ------------------------------------------------------------------ reference line

// The reference trip: the reference vehicle on the reference line from station A,
// driven along the reference leader's speed curve in 10 ms periods.
struct ReferenceTrip {
  config::VehicleParams params = reference_vehicle();
  config::Line line =
      config::load_line(std::string(IFOM_SOURCE_DIR) + "/data/lines/reference_line.yaml");
  config::SpeedCurve profile =
      config::load_speed_curve(std::string(IFOM_SOURCE_DIR) + "/data/curves/leader_A_to_B.csv");
  static constexpr double kStart_m = 200.0; // station A
  static constexpr double kPeriod_s = 0.01;

  // Calls step(x0, v0, x1, v1, dt) for every period of the first duration_s of the
  // trip (the front's chainage [m] and speed [m/s] at both ends, the period [s]).
  template <typename Step> void drive(double duration_s, Step &&step) const {
    double x = kStart_m;
    double v = 0.0;
    for (double t = 0.0; t < duration_s; t += kPeriod_s) {
      const double v1 = config::speed_curve_at(profile, t + kPeriod_s).speed_mps;
      const double x1 = x + 0.5 * (v + v1) * kPeriod_s;
      step(x, v, x1, v1, kPeriod_s);
      x = x1;
      v = v1;
    }
  }
};

// The reference leader's speed curve from A over the reference line's three curves
// to B, on the ISO 8608 class A surface, for the three loads of the reference
// formation: D stays below 0.8 everywhere, and its maximum lies on the curve with the
// largest quasi-static unbalanced lateral acceleration |v^2/R - g tan e| on that run
// (the first curve, R 300 m at 0.08 rad taken at about 19 m/s; the paper also finds
// its maxima on the first curve).
TEST(MultibodyPlant, ReferenceLineLeaderProfile) {
  const ReferenceTrip trip;
  const config::VehicleParams &params = trip.params;
  const config::Line &line = trip.line;
  for (const double load_kg : {1500.0, 4000.0, 8000.0}) {
    MultibodyPlant plant(params, params.empty_mass_kg + load_kg, line, environment(), kPlantSeed,
                         ReferenceTrip::kStart_m);
    const LineGeometry geometry(line);
    double max_d = 0.0;
    double max_d_centre_m = 0.0;
    std::vector<double> unbalanced(line.curves.size(), 0.0);
    trip.drive(trip.profile.time_s.back(),
               [&](double x0, double v0, double x, double v, double dt) {
                 plant.step(x0, v0, x, v, dt);
                 const double centre_m = x - 0.5 * params.length_m;
                 const double d = plant.outputs().overturning_coefficient;
                 if (d > max_d) {
                   max_d = d;
                   max_d_centre_m = centre_m;
                 }
                 for (std::size_t c = 0; c < line.curves.size(); ++c) {
                   const config::Curve &curve = line.curves[c];
                   if (centre_m >= curve.start_m && centre_m <= curve.end_m) {
                     const TrackConditions tc = geometry.conditions_at(centre_m);
                     const double a = std::abs(v * v * std::abs(tc.curvature_per_m) -
                                               kGravity_mps2 * std::tan(tc.superelevation_rad));
                     unbalanced[c] = std::max(unbalanced[c], a);
                   }
                 }
               });
    const std::size_t worst = static_cast<std::size_t>(
        std::max_element(unbalanced.begin(), unbalanced.end()) - unbalanced.begin());
    std::printf("load %5.0f kg: max D %.4f with the centre at %.1f m; worst curve %zu "
                "(unbalanced %.3f m/s^2); %ld substeps, %ld contact mode changes\n",
                load_kg, max_d, max_d_centre_m, worst, unbalanced[worst],
                plant.stepper_statistics().substeps, plant.stepper_statistics().mode_changes);
    EXPECT_LT(max_d, 0.8);
    EXPECT_EQ(worst, 0u);
    // The maximum lies on that curve or within one car length of its ends (a
    // transition's twist acts while a bogie is still on it).
    EXPECT_GE(max_d_centre_m, line.curves[worst].start_m - params.length_m);
    EXPECT_LE(max_d_centre_m, line.curves[worst].end_m + params.length_m);
  }
}

// The plant's stepper (exact discretisation, 2 ms substeps) against the reference:
// the same model integrated by CVODE BDF on its nonlinear right-hand side at rtol 1e-8.
// The stretch: the reference leader's speed curve from A for 45 s, over the first
// curve (R 300 m, where D is largest, side wheels lifting off at full load) to the
// start of the second, on the ISO 8608 class A surface, lightest and full load. Every
// step: D (vehicle and per bogie) within 0.005, each bogie side's wheel load within
// 0.5 % of the reference's; the maxima of D within 0.005.
TEST(MultibodyPlant, StepperMatchesTightToleranceReference) {
  const ReferenceTrip trip;
  const config::VehicleParams &params = trip.params;
  const double stretch_s = 45.0;
  MultibodyIntegration reference;
  reference.method = MultibodyIntegration::Method::cvode_reference;
  reference.tolerances = {1e-8, 1e-10, 1e-8};
  for (const double load_kg : {1500.0, kFullLoad_kg}) {
    const double mass_kg = params.empty_mass_kg + load_kg;
    MultibodyPlant plant(params, mass_kg, trip.line, environment(), kPlantSeed,
                         ReferenceTrip::kStart_m);
    MultibodyPlant exact(params, mass_kg, trip.line, environment(), kPlantSeed,
                         ReferenceTrip::kStart_m, reference);
    double max_d = 0.0;
    double max_d_reference = 0.0;
    double worst_d = 0.0;
    double worst_load = 0.0;
    trip.drive(stretch_s, [&](double x0, double v0, double x1, double v1, double dt) {
      plant.step(x0, v0, x1, v1, dt);
      exact.step(x0, v0, x1, v1, dt);
      const MultibodyOutputs &got = plant.outputs();
      const MultibodyOutputs &want = exact.outputs();
      max_d = std::max(max_d, got.overturning_coefficient);
      max_d_reference = std::max(max_d_reference, want.overturning_coefficient);
      worst_d =
          std::max(worst_d, std::abs(got.overturning_coefficient - want.overturning_coefficient));
      for (std::size_t b = 0; b < kBogieCount; ++b) {
        worst_d = std::max(worst_d, std::abs(got.overturning[b] - want.overturning[b]));
        worst_load = std::max(worst_load, std::abs(got.left_load_N[b] / want.left_load_N[b] - 1.0));
        worst_load =
            std::max(worst_load, std::abs(got.right_load_N[b] / want.right_load_N[b] - 1.0));
      }
    });
    std::printf("load %5.0f kg: max D %.5f (reference %.5f); largest difference D %.2e, "
                "wheel load per side %.3f %%; %ld contact mode changes\n",
                load_kg, max_d, max_d_reference, worst_d, 100.0 * worst_load,
                plant.stepper_statistics().mode_changes);
    EXPECT_NEAR(max_d, max_d_reference, 0.005);
    EXPECT_LT(worst_d, 0.005);
    EXPECT_LT(worst_load, 0.005);
  }
}

} // namespace
} // namespace ifom::plant
