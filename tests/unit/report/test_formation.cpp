// The formation indices (tools/report/include/ifom/report/formation.hpp) on small
// hand-made series whose answers are worked out by hand in the comments.
#include "ifom/report/formation.hpp"
#include "ifom/report/plots.hpp"
#include "ifom/report/report.hpp"
#include "report_test_helpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ifom::report {
namespace {

using test::kTight;
constexpr double kGravity_mps2 = 9.81;
constexpr double kVehicleLength_m = 13.5;

config::ScenarioVehicle vehicle(const std::string &id, double idle_time_s,
                                double emergency_deceleration_mps2) {
  config::ScenarioVehicle v;
  v.id = id;
  v.params.length_m = kVehicleLength_m;
  v.params.max_speed_mps = 22.0;
  v.params.emergency_brake_idle_time_s = idle_time_s;
  v.params.emergency_brake_deceleration_mps2 = emergency_deceleration_mps2;
  return v;
}

config::ControllerParams controller() {
  config::ControllerParams c;
  c.safety_margin_m = 2.0;       // L_safe
  c.max_formation_size = 8;      // n
  c.standstill_distance_m = 5.0; // d_stop
  c.time_gap_s = 0.25;           // t_s
  c.max_acceleration_mps2 = 1.0;
  c.max_deceleration_mps2 = 1.0;
  return c;
}

config::Environment environment() {
  config::Environment e;
  e.gravity_mps2 = kGravity_mps2;
  return e;
}

TimeSeries motion_record(const std::string &id, const std::vector<double> &time_s,
                         const std::vector<double> &position_m,
                         const std::vector<double> &speed_mps,
                         const std::vector<double> &acceleration_mps2,
                         const std::vector<double> &grade) {
  return TimeSeries(id + ".csv",
                    {std::string(column::time), std::string(column::position),
                     std::string(column::speed), std::string(column::acceleration),
                     std::string(column::grade)},
                    {time_s, position_m, speed_mps, acceleration_mps2, grade});
}

using test::find_row;

// ------------------------------------------------------------------ Eq. 2-6

TEST(SpeedDifference, RearMinusFrontPositiveWhenTheRearClosesIn) {
  const auto k = speed_difference_mps({10.0, 10.0, 10.0}, {10.5, 10.5, 9.0});
  ASSERT_EQ(k.size(), 3u);
  EXPECT_NEAR(k[0], 0.5, kTight);
  EXPECT_NEAR(k[2], -1.0, kTight);
}

TEST(SpeedDifferenceLimits, AreComputedFromTheParameters) {
  // The paper's example: L_safe 2 m, t_free 1 s, v_max 22 m/s, n 8: 2 and -22/7.
  const auto paper = speed_difference_limits(2.0, 1.0, 22.0, 8);
  EXPECT_NEAR(paper.positive_mps, 2.0, kTight);
  EXPECT_NEAR(paper.negative_mps, -22.0 / 7.0, kTight);
  // Another rear vehicle and formation size: 2 / 0.8 = 2.5, -20 / 3.
  const auto other = speed_difference_limits(2.0, 0.8, 20.0, 4);
  EXPECT_NEAR(other.positive_mps, 2.5, kTight);
  EXPECT_NEAR(other.negative_mps, -20.0 / 3.0, kTight);
  EXPECT_THROW((void)speed_difference_limits(2.0, 0.0, 22.0, 8), std::invalid_argument);
  EXPECT_THROW((void)speed_difference_limits(2.0, 1.0, 22.0, 1), std::invalid_argument);
}

// ------------------------------------------------------------------ Eq. 9-10

TEST(MinimumSafeDistance, HandCalculationWithTwoVehiclesOnTwoGrades) {
  // Front i: v 10 m/s, t_free 1.0 s, a_e 1.4 m/s^2, grade +0.02 (uphill):
  //   a_ground = 9.81 * 0.02 = 0.1962, a_e + a_ground = 1.5962
  //   L_istop = 10 * 1.0 + 10^2 / (2 * 1.5962) = 10 + 31.324395 = 41.324395 m
  // Rear j: v 10.5 m/s, t_free 0.8 s, a_e 1.2 m/s^2, grade -0.03 (downhill):
  //   a_ground = 9.81 * -0.03 = -0.2943, a_e + a_ground = 0.9057
  //   L_jstop = 10.5 * 0.8 + 10.5^2 / (2 * 0.9057) = 8.4 + 60.864525 = 69.264525 m
  // D_vmin = L_jstop - L_istop + L_safe = 69.264525 - 41.324395 + 2 = 29.940129 m
  const BrakingState front{10.0, 1.0, 1.4, 0.02};
  const BrakingState rear{10.5, 0.8, 1.2, -0.03};
  EXPECT_NEAR(ground_acceleration_mps2(0.02, kGravity_mps2), 0.1962, kTight);
  EXPECT_NEAR(emergency_stopping_distance_m(10.0, 1.0, 1.4, 0.1962), 41.324395, 1e-6);
  EXPECT_NEAR(emergency_stopping_distance_m(10.5, 0.8, 1.2, -0.2943), 69.264525, 1e-6);
  EXPECT_NEAR(minimum_safe_distance_m(front, rear, 2.0, kGravity_mps2), 29.940129, 1e-6);
}

TEST(MinimumSafeDistance, UphillShortensTheStopDownhillLengthensIt) {
  const double level = emergency_stopping_distance_m(10.0, 1.0, 1.4, 0.0);
  EXPECT_LT(
      emergency_stopping_distance_m(10.0, 1.0, 1.4, ground_acceleration_mps2(0.03, kGravity_mps2)),
      level);
  EXPECT_GT(
      emergency_stopping_distance_m(10.0, 1.0, 1.4, ground_acceleration_mps2(-0.03, kGravity_mps2)),
      level);
  // Both standing: only L_safe remains.
  EXPECT_NEAR(minimum_safe_distance_m({0, 1, 1.4, 0.03}, {0, 1, 1.4, -0.03}, 2.0, kGravity_mps2),
              2.0, kTight);
  // A brake that cannot beat the grade: Eq. 9 has no value.
  EXPECT_THROW((void)emergency_stopping_distance_m(10.0, 1.0, 0.2, -0.3), std::domain_error);
}

TEST(Gap, IsFromTheFrontVehiclesRearToTheRearVehiclesFront) {
  EXPECT_NEAR(gap_m(100.0, 13.5, 80.0), 6.5, kTight);
  EXPECT_NEAR(desired_gap_m(5.0, 0.25, 10.0), 7.5, kTight);
}

// ------------------------------------------------------------------ phases

TEST(Phases, FromTheLeadersAccelerationThenSpeed) {
  EXPECT_EQ(classify_phase(0.0, 0.0), Phase::standstill);
  EXPECT_EQ(classify_phase(0.0, 0.3), Phase::starting); // moving off from rest
  EXPECT_EQ(classify_phase(10.0, 0.04), Phase::cruising);
  EXPECT_EQ(classify_phase(10.0, -0.06), Phase::braking);
  EXPECT_STREQ(phase_name(Phase::braking), "braking");
}

TEST(Phases, FinalBrakingIsTheLastBrakingRunNotFollowedByStarting) {
  using P = Phase;
  // speed restriction brake at 2, final brake 5-6, then a creep (cruising) and the stop
  const std::vector<Phase> run = {P::standstill, P::starting, P::braking,
                                  P::cruising,   P::cruising, P::braking,
                                  P::braking,    P::cruising, P::standstill};
  EXPECT_EQ(final_braking_start(run), 5u);
  // accelerating again after the last braking: the record ends before the final braking
  EXPECT_EQ(final_braking_start({P::starting, P::braking, P::cruising, P::starting}), 4u);
  EXPECT_EQ(final_braking_start({P::standstill, P::starting, P::cruising}), 3u);
}

// ------------------------------------------------------------------ Eq. 25, stability

TEST(Convergence, FirstRowFromWhichBothErrorsStayWithinTheTolerances) {
  //                 row: 0    1    2    3    4     5    6    7
  const std::vector<double> e = {2.0, 0.4, 0.3, 0.9, 0.2, -0.45, 0.1, 3.0};
  const std::vector<double> dv = {0.5, 0.0, 0.0, 0.0, 0.05, 0.0, -0.1, 1.0};
  // window [0, 7): row 3 breaks the first settling, rows 4-6 hold
  EXPECT_EQ(convergence_index(e, dv, 0, 7, 0.5, 0.1), std::optional<std::size_t>(4));
  // the window reaching row 7 (out of tolerance): never converged
  EXPECT_FALSE(convergence_index(e, dv, 0, 8, 0.5, 0.1));
  EXPECT_FALSE(convergence_index(e, dv, 5, 5, 0.5, 0.1));
  // window starting inside the settled part: converged at its start
  EXPECT_EQ(convergence_index(e, dv, 5, 7, 0.5, 0.1), std::optional<std::size_t>(5));
}

TEST(StringStability, RatioOfTheRearPairsMaximumErrorToTheFrontPairs) {
  EXPECT_NEAR(*error_ratio(2.0, 1.0), 0.5, kTight); // shrinking towards the rear
  EXPECT_NEAR(*error_ratio(1.0, 1.5), 1.5, kTight); // growing
  EXPECT_FALSE(error_ratio(0.0, 1.0));
}

TEST(AlignRows, KeepsTheInstantsEveryRecordHolds) {
  const std::vector<double> a = {0.0, 0.01, 0.02, 0.03, 0.04};
  const std::vector<double> b = {0.01, 0.02, 0.04, 0.05}; // starts later, misses 0.03
  const auto rows = align_rows({&a, &b});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], (std::vector<std::size_t>{1, 2, 4}));
  EXPECT_EQ(rows[1], (std::vector<std::size_t>{0, 1, 2}));
}

// ------------------------------------------------------------------ a formation

// Three vehicles over t = 0 .. 1 s (0.1 s steps), all cruising:
//   V1 at 10 m/s from x = 100, grade +0.02;
//   V2 at 10.5 m/s, gap 10 m at t = 0 (x = 100 - 13.5 - 10 = 76.5), grade -0.03,
//     so K_v12 = +0.5 and the gap shrinks 0.05 m a step to 9.5 m;
//   V3 at 10 m/s, gap 8.5 m behind V2 at t = 0 (x = 76.5 - 13.5 - 8.5 = 54.5), level,
//     so K_v23 = -0.5 and the gap grows 0.05 m a step to 9.0 m.
struct HandMadeFormation {
  std::vector<config::ScenarioVehicle> vehicles{vehicle("V1", 1.0, 1.4), vehicle("V2", 0.8, 1.2),
                                                vehicle("V3", 1.0, 1.4)};
  std::vector<TimeSeries> series;
  HandMadeFormation() {
    std::vector<double> t, x1, x2, x3;
    for (int k = 0; k <= 10; ++k) {
      const double ts = 0.1 * k;
      t.push_back(ts);
      x1.push_back(100.0 + 10.0 * ts);
      x2.push_back(76.5 + 10.5 * ts);
      x3.push_back(54.5 + 10.0 * ts);
    }
    const std::vector<double> zero(t.size(), 0.0);
    series.push_back(motion_record("V1", t, x1, std::vector<double>(t.size(), 10.0), zero,
                                   std::vector<double>(t.size(), 0.02)));
    series.push_back(motion_record("V2", t, x2, std::vector<double>(t.size(), 10.5), zero,
                                   std::vector<double>(t.size(), -0.03)));
    series.push_back(motion_record("V3", t, x3, std::vector<double>(t.size(), 10.0), zero, zero));
  }
  FormationMetrics compute() const {
    std::vector<FormationMember> members;
    for (std::size_t v = 0; v < vehicles.size(); ++v) {
      members.push_back({&vehicles[v], &series[v]});
    }
    return compute_formation_metrics(members, controller(), environment());
  }
};

TEST(FormationMetrics, ConstantSpeedsGiveTheHandComputedIndices) {
  const FormationMetrics f = HandMadeFormation().compute();
  ASSERT_EQ(f.pairs.size(), 2u);
  EXPECT_EQ(f.common_rows, 11u);
  EXPECT_NEAR(f.max_speed_mps, 22.0, kTight);
  EXPECT_NEAR(*f.leader_departure_s, 0.0, kTight);
  EXPECT_FALSE(f.braking_start_s);

  const PairMetrics &p12 = f.pairs[0];
  EXPECT_EQ(p12.front_id, "V1");
  EXPECT_EQ(p12.rear_id, "V2");
  EXPECT_NEAR(p12.speed_difference_max.value, 0.5, kTight);
  EXPECT_NEAR(p12.speed_difference_min.value, 0.5, kTight);
  EXPECT_EQ(p12.speed_difference_max.phase, Phase::cruising);
  EXPECT_NEAR(p12.limits.positive_mps, 2.0 / 0.8, kTight); // rear V2's t_free
  EXPECT_NEAR(p12.limits.negative_mps, -22.0 / 7.0, kTight);
  // D_vmin12 is the hand calculation above at every row (same speeds and grades):
  // 29.940129 m. The smallest margin is where the gap is smallest, t = 1 s, 9.5 m:
  // 9.5 - 29.940129 = -20.440129 m (Eq. 10 violated).
  EXPECT_NEAR(p12.minimum_safe_gap_m.front(), 29.940129, 1e-6);
  EXPECT_NEAR(p12.gap_max.value, 10.0, 1e-9);
  EXPECT_NEAR(p12.gap_min.value, 9.5, 1e-9);
  EXPECT_NEAR(p12.smallest_margin.value, 9.5 - 29.940129, 1e-6);
  EXPECT_NEAR(p12.smallest_margin.time_s, 1.0, kTight);
  EXPECT_NEAR(p12.smallest_margin.rear_position_m, 76.5 + 10.5, 1e-9);
  // |v_i - v_j| = 0.5 > 0.1 throughout: never converged.
  EXPECT_FALSE(p12.convergence_time_s);
  // e_12 = gap - (5 + 0.25 * 10.5) = gap - 7.625: 2.375 at t = 0 .. 1.875 at t = 1.
  EXPECT_NEAR(p12.max_abs_spacing_error.value, 2.375, 1e-9);
  EXPECT_NEAR(p12.max_abs_spacing_error.time_s, 0.0, kTight);
  EXPECT_FALSE(p12.error_ratio_to_front_pair);

  const PairMetrics &p23 = f.pairs[1];
  EXPECT_NEAR(p23.speed_difference_max.value, -0.5, kTight);
  EXPECT_NEAR(p23.speed_difference_min.value, -0.5, kTight);
  // V2 in front (10.5 m/s, t_free 0.8, a_e 1.2, grade -0.03: L_2stop = 69.264525 m, as
  // above), V3 behind it (10 m/s, t_free 1.0, a_e 1.4, level):
  //   L_3stop = 10 * 1.0 + 10^2 / (2 * 1.4) = 10 + 35.714286 = 45.714286 m
  //   D_vmin23 = 45.714286 - 69.264525 + 2 = -21.550239 m (the front one stops later).
  EXPECT_NEAR(p23.minimum_safe_gap_m.front(), -21.550239, 1e-6);
  // e_23 = gap - (5 + 0.25 * 10) = gap - 7.5: 1.0 at t = 0 .. 1.5 at t = 1.
  EXPECT_NEAR(p23.max_abs_spacing_error.value, 1.5, 1e-9);
  // String stability: 1.5 / 2.375 = 0.631579 (< 1, shrinking).
  EXPECT_NEAR(*p23.error_ratio_to_front_pair, 1.5 / 2.375, 1e-9);
}

// Two vehicles, t = 0 .. 9 s (1 s steps). The leader starts (rows 0-2), cruises at
// 3 m/s (rows 3-6), brakes (rows 7-8) and stands (row 9): departure at row 1 (first
// v > 0.01), final braking from row 7. The rear's spacing error e and speed
// difference are set row by row: rows 4-6 are within 0.5 m and 0.1 m/s, row 3 is not
// (e 0.6, dv 0.2): t_k = 4 s, 3 s after the departure. Row 7 (e = 3 m) lies in the
// braking phase and does not undo the convergence, but it is the largest |e|.
TEST(FormationMetrics, ConvergesWhenSpacingAndSpeedSettleBeforeTheFinalBraking) {
  const std::vector<double> t = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  const std::vector<double> v1 = {0, 1, 2, 3, 3, 3, 3, 2, 1, 0};
  const std::vector<double> a1 = {0.5, 1, 1, 0, 0, 0, 0, -1, -1, 0};
  const std::vector<double> v2 = {0, 0.5, 1.5, 2.8, 3, 3, 3.05, 2.2, 1.1, 0};
  const std::vector<double> e = {0, 0.2, 0.8, 0.6, 0.4, -0.3, 0.1, 3.0, 0, 0};
  std::vector<double> x1, x2;
  for (std::size_t k = 0; k < t.size(); ++k) {
    x1.push_back(100.0 + 10.0 * static_cast<double>(k));
    x2.push_back(x1[k] - kVehicleLength_m - (5.0 + 0.25 * v2[k] + e[k]));
  }
  const std::vector<double> level(t.size(), 0.0);
  const std::vector<config::ScenarioVehicle> vehicles = {vehicle("A", 1.0, 1.4),
                                                         vehicle("B", 1.0, 1.4)};
  const std::vector<TimeSeries> series = {motion_record("A", t, x1, v1, a1, level),
                                          motion_record("B", t, x2, v2, level, level)};
  const FormationMetrics f = compute_formation_metrics(
      {{&vehicles[0], &series[0]}, {&vehicles[1], &series[1]}}, controller(), environment());
  EXPECT_NEAR(*f.leader_departure_s, 1.0, kTight);
  EXPECT_NEAR(*f.braking_start_s, 7.0, kTight);
  const PairMetrics &p = f.pairs.front();
  ASSERT_TRUE(p.convergence_time_s);
  EXPECT_NEAR(*p.convergence_time_s, 4.0, kTight);
  EXPECT_NEAR(*p.convergence_after_departure_s, 3.0, kTight);
  EXPECT_NEAR(p.max_abs_spacing_error.value, 3.0, 1e-9);
  EXPECT_EQ(p.max_abs_spacing_error.phase, Phase::braking);
  // K = v2 - v1: largest +0.2 at row 7 (braking), smallest -0.5 first at row 1 (starting).
  EXPECT_NEAR(p.speed_difference_max.value, 0.2, 1e-9);
  EXPECT_EQ(p.speed_difference_max.phase, Phase::braking);
  EXPECT_NEAR(p.speed_difference_min.value, -0.5, 1e-9);
  EXPECT_EQ(p.speed_difference_min.phase, Phase::starting);
}

TEST(FormationMetrics, MissingGradeColumnIsAnInputError) {
  const std::vector<double> t = {0, 1};
  const std::vector<config::ScenarioVehicle> vehicles = {vehicle("A", 1.0, 1.4),
                                                         vehicle("B", 1.0, 1.4)};
  const TimeSeries a(
      "A.csv", column_names({column::time, column::position, column::speed, column::acceleration}),
      {t, {100, 110}, {10, 10}, {0, 0}});
  const TimeSeries b = motion_record("B", t, {80, 90}, {10, 10}, {0, 0}, {0, 0});
  try {
    (void)compute_formation_metrics({{&vehicles[0], &a}, {&vehicles[1], &b}}, controller(),
                                    environment());
    FAIL() << "expected InputError";
  } catch (const InputError &e) {
    EXPECT_NE(std::string(e.what()).find("grade"), std::string::npos) << e.what();
  }
}

// ------------------------------------------------------------------ Table 1

RunReport report_with(std::optional<FormationMetrics> formation) {
  RunReport r;
  r.scenario_name = "formation";
  r.period_s = 0.1;
  r.jerk_window_s = kDefaultJerkWindow_s;
  for (const char *id : {"V1", "V2", "V3"}) {
    VehicleMetrics m;
    m.vehicle_id = id;
    m.jerk.max_abs_mps3 = 0.5;
    m.comfort_acceleration_mps2 = 1.0;
    m.comfort_deceleration_mps2 = 1.0;
    r.vehicles.push_back(m);
  }
  if (formation) {
    r.formations.push_back(std::move(*formation));
  }
  r.formation_source = "--formation";
  return r;
}

TEST(Table1, FormationRowsFirstThenOverturningNeverWithAValueThenJerk) {
  const auto rows = table1_rows(report_with(HandMadeFormation().compute()));
  ASSERT_GE(rows.size(), 4u);
  EXPECT_EQ(rows[0].key, "k_v1_2_max_pos");
  EXPECT_EQ(rows[1].key, "k_v1_2_max_neg");
  EXPECT_EQ(rows[2].key, "k_v2_3_max_pos");
  EXPECT_EQ(rows[3].key, "k_v2_3_max_neg");
  EXPECT_EQ(rows[0].name.rfind("K_v12max+", 0), 0u) << rows[0].name;
  EXPECT_EQ(judge(find_row(rows, "k_v1_2_max_pos")), Verdict::pass); // 0.5 < 2.5
  EXPECT_EQ(judge(find_row(rows, "d_v1_2_margin")), Verdict::fail);  // -20.44 m
  EXPECT_EQ(judge(find_row(rows, "d_v1_2_min")), Verdict::pass);     // 9.5 m > 0
  EXPECT_EQ(find_row(rows, "k_v1_2_max_pos").phase, "cruising");
  for (const char *key : {"d_1_overturning", "d_2_overturning", "d_3_overturning"}) {
    const IndexRow &d = find_row(rows, key);
    EXPECT_FALSE(d.result) << key;
    EXPECT_EQ(d.missing_text, "not computed (the record has no multibody columns)");
    EXPECT_EQ(judge(d), Verdict::not_available);
  }
  EXPECT_EQ(judge(find_row(rows, "j_v3")), Verdict::pass);
  EXPECT_EQ(find_row(rows, "t_k1_2").missing_text, "not converged");
  EXPECT_NEAR(*find_row(rows, "e_2_3_ratio").result, 1.5 / 2.375, 1e-9);
}

TEST(Table1, StrictLimitsFailOnTheBound) {
  IndexRow r;
  r.limit_kind = LimitKind::less_than;
  r.limit = 2.0;
  r.result = 2.0;
  EXPECT_EQ(judge(r), Verdict::fail);
  r.result = 1.999;
  EXPECT_EQ(judge(r), Verdict::pass);
  r.limit_kind = LimitKind::greater_than;
  r.limit = 0.0;
  r.result = 0.0;
  EXPECT_EQ(judge(r), Verdict::fail); // D_v - D_vmin must stay > 0
}

TEST(Table1, WithoutAFormationOnlyTheVehicleRowsAndTheSectionSaysSo) {
  const RunReport r = report_with(std::nullopt);
  const auto rows = table1_rows(r);
  EXPECT_EQ(rows.front().key, "d_1_overturning");
  const std::string md = markdown_report(r);
  EXPECT_NE(md.find("## Formation\n\nno formation in this run\n"), std::string::npos) << md;
  const std::string js = json_report(r);
  EXPECT_NE(js.find("\"formations\": [],"), std::string::npos) << js;
  EXPECT_NE(js.find("\"d_1_overturning\": {\"result\": null, \"limit\": 0.8000, \"limit_kind\": "
                    "\"at_most\", \"pass\": null"),
            std::string::npos)
      << js;
}

TEST(Table1, JsonIsStableAndCarriesTheFormationAndThePhase) {
  const RunReport r = report_with(HandMadeFormation().compute());
  const std::string js = json_report(r);
  EXPECT_EQ(js, json_report(report_with(HandMadeFormation().compute())));
  EXPECT_NE(js.find("\"order\": [\"V1\", \"V2\", \"V3\"]"), std::string::npos) << js;
  EXPECT_NE(js.find("\"k_v1_2_max_pos\": {\"result\": 0.500, \"limit\": 2.500, \"limit_kind\": "
                    "\"less_than\", \"pass\": true, \"unit\": \"m/s\", \"at_time_s\": 0.000, "
                    "\"at_position_m\": 76.500, \"phase\": \"cruising\"}"),
            std::string::npos)
      << js;
  const std::string md = markdown_report(r);
  EXPECT_NE(md.find("| K_v12max+: largest v_j - v_i (Eq. 2-3, < L_safe/t_free) (V1 -> V2) | "
                    "0.500 | < 2.500 | pass | m/s | t = 0.000 s, x = 76.500 m, cruising |"),
            std::string::npos)
      << md;
}

TEST(PlotScript, GapPictureHasTheGapAndTheMinimumSafeDistanceOfEveryPair) {
  const auto specs = plot_specs(true);
  const auto gap = std::find_if(specs.begin(), specs.end(),
                                [](const PlotSpec &s) { return s.kind == PlotKind::gap_time; });
  ASSERT_NE(gap, specs.end());
  const std::string gp =
      plot_script(*gap, {"V1", "V2", "V3"}, {{"pair_V1_V2", "V1-V2"}, {"pair_V2_V3", "V2-V3"}}, {},
                  kComfortJerkLimit_mps3);
  EXPECT_NE(gp.find("'pair_V1_V2.dat' using 1:3"), std::string::npos) << gp;
  EXPECT_NE(gp.find("'pair_V2_V3.dat' using 1:4"), std::string::npos) << gp;
  // Without a formation no pair picture is made.
  for (const auto &s : plot_specs(false)) {
    EXPECT_FALSE(s.per_pair) << s.name;
  }
}

} // namespace
} // namespace ifom::report
