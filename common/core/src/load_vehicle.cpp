#include "ifom/common/scenario_loader.hpp"

#include "loader_common.hpp"
#include "param_reader.hpp"

#include <limits>

namespace ifom::config {

namespace fs = std::filesystem;
using detail::Bounds;
using detail::MapReader;
using detail::non_negative;
using detail::number_text;
using detail::positive;
using detail::read_id;

namespace {

// The multibody block of a vehicle file (read after the vehicle's own fields, whose
// length and mass it is checked against).
MultibodyParams read_multibody_params(const MapReader &vehicle, const VehicleParams &p) {
  const MapReader r = vehicle.map("multibody", {"description",
                                                "bogie_mass_kg",
                                                "body_roll_gyration_radius_m",
                                                "body_pitch_gyration_radius_m",
                                                "bogie_roll_gyration_radius_m",
                                                "bogie_pitch_gyration_radius_m",
                                                "bogie_half_spacing_m",
                                                "bogie_cg_height_m",
                                                "l_bz_m",
                                                "l_fz_m",
                                                "air_spring_half_spacing_m",
                                                "secondary_vertical_stiffness_N_per_m",
                                                "secondary_vertical_damping_Ns_per_m",
                                                "secondary_lateral_stiffness_N_per_m",
                                                "secondary_lateral_damping_Ns_per_m",
                                                "running_tyre_half_spacing_m",
                                                "running_tyre_stiffness_N_per_m",
                                                "running_tyre_damping_Ns_per_m",
                                                "beam_half_width_m",
                                                "guide_wheels_per_bogie_side",
                                                "guide_wheel_height_m",
                                                "guide_wheel_stiffness_N_per_m",
                                                "guide_wheel_damping_Ns_per_m",
                                                "stabilizing_wheels_per_bogie_side",
                                                "stabilizing_wheel_height_m",
                                                "stabilizing_wheel_stiffness_N_per_m",
                                                "stabilizing_wheel_damping_Ns_per_m"});
  constexpr std::int64_t max_side_wheels = 8;
  constexpr Bounds below_beam_top{-std::numeric_limits<double>::infinity(), 0.0, false, true};
  MultibodyParams m;
  (void)r.string_or("description", "");
  m.bogie_mass_kg = r.param("bogie_mass_kg", positive);
  if (2.0 * m.bogie_mass_kg >= p.empty_mass_kg) {
    r.fail("bogie_mass_kg.value", "two bogies must weigh less than empty_mass_kg (" +
                                      number_text(p.empty_mass_kg) + "), got 2 x " +
                                      number_text(m.bogie_mass_kg));
  }
  m.body_roll_gyration_radius_m = r.param("body_roll_gyration_radius_m", positive);
  m.body_pitch_gyration_radius_m = r.param("body_pitch_gyration_radius_m", positive);
  m.bogie_roll_gyration_radius_m = r.param("bogie_roll_gyration_radius_m", positive);
  m.bogie_pitch_gyration_radius_m = r.param("bogie_pitch_gyration_radius_m", positive);
  m.bogie_half_spacing_m = r.param("bogie_half_spacing_m", positive);
  if (m.bogie_half_spacing_m + p.bogie_half_wheelbase_m > 0.5 * p.length_m) {
    r.fail("bogie_half_spacing_m.value",
           "the outer axles (bogie_half_spacing_m + bogie_half_wheelbase_m " +
               number_text(p.bogie_half_wheelbase_m) + ") must lie within half the length " +
               number_text(0.5 * p.length_m) + ", got " + number_text(m.bogie_half_spacing_m));
  }
  if (m.bogie_half_spacing_m <= p.bogie_half_wheelbase_m) {
    r.fail("bogie_half_spacing_m.value", "must be > bogie_half_wheelbase_m (" +
                                             number_text(p.bogie_half_wheelbase_m) + "), got " +
                                             number_text(m.bogie_half_spacing_m));
  }
  m.bogie_cg_height_m = r.param("bogie_cg_height_m");
  m.l_bz_m = r.param("l_bz_m", positive);
  m.l_fz_m = r.param("l_fz_m", positive);
  m.air_spring_half_spacing_m = r.param("air_spring_half_spacing_m", positive);
  m.secondary_vertical_stiffness_N_per_m =
      r.param("secondary_vertical_stiffness_N_per_m", positive);
  m.secondary_vertical_damping_Ns_per_m =
      r.param("secondary_vertical_damping_Ns_per_m", non_negative);
  m.secondary_lateral_stiffness_N_per_m = r.param("secondary_lateral_stiffness_N_per_m", positive);
  m.secondary_lateral_damping_Ns_per_m =
      r.param("secondary_lateral_damping_Ns_per_m", non_negative);
  m.running_tyre_half_spacing_m = r.param("running_tyre_half_spacing_m", positive);
  m.running_tyre_stiffness_N_per_m = r.param("running_tyre_stiffness_N_per_m", positive);
  m.running_tyre_damping_Ns_per_m = r.param("running_tyre_damping_Ns_per_m", non_negative);
  m.beam_half_width_m = r.param("beam_half_width_m", positive);
  if (m.running_tyre_half_spacing_m > m.beam_half_width_m) {
    r.fail("running_tyre_half_spacing_m.value",
           "the running tyres must stand on the beam: must be <= beam_half_width_m (" +
               number_text(m.beam_half_width_m) + "), got " +
               number_text(m.running_tyre_half_spacing_m));
  }
  m.guide_wheels_per_bogie_side =
      static_cast<int>(r.int_param("guide_wheels_per_bogie_side", 1, max_side_wheels));
  m.guide_wheel_height_m = r.param("guide_wheel_height_m", below_beam_top);
  m.guide_wheel_stiffness_N_per_m = r.param("guide_wheel_stiffness_N_per_m", positive);
  m.guide_wheel_damping_Ns_per_m = r.param("guide_wheel_damping_Ns_per_m", non_negative);
  m.stabilizing_wheels_per_bogie_side =
      static_cast<int>(r.int_param("stabilizing_wheels_per_bogie_side", 1, max_side_wheels));
  m.stabilizing_wheel_height_m = r.param("stabilizing_wheel_height_m", below_beam_top);
  if (m.stabilizing_wheel_height_m >= m.guide_wheel_height_m) {
    r.fail("stabilizing_wheel_height_m.value",
           "the stabilizing wheels run below the guide wheels: must be < guide_wheel_height_m (" +
               number_text(m.guide_wheel_height_m) + "), got " +
               number_text(m.stabilizing_wheel_height_m));
  }
  m.stabilizing_wheel_stiffness_N_per_m = r.param("stabilizing_wheel_stiffness_N_per_m", positive);
  m.stabilizing_wheel_damping_Ns_per_m =
      r.param("stabilizing_wheel_damping_Ns_per_m", non_negative);
  return m;
}

} // namespace

VehicleParams load_vehicle_params(const fs::path &vehicle_file) {
  VehicleParams p;
  const MapReader r = detail::param_file(vehicle_file, vehicle_spec(), {"type_id", "multibody"}, p);
  p.type_id = read_id(r, "type_id");
  detail::read_params(r, vehicle_spec(), p);
  p.multibody = read_multibody_params(r, p);
  return p;
}

} // namespace ifom::config
