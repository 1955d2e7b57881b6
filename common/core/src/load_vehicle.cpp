#include "ifom/common/scenario_loader.hpp"

#include "loader_common.hpp"
#include "param_reader.hpp"

namespace ifom::config {

namespace fs = std::filesystem;
using detail::MapReader;
using detail::number_text;
using detail::read_id;

namespace {

// The multibody block of a vehicle file (read after the vehicle's own fields, whose
// length and mass it is checked against).
MultibodyParams read_multibody_params(const MapReader &vehicle, const VehicleParams &p) {
  const MapReader r =
      vehicle.map("multibody", detail::spec_keys(multibody_spec(), {"description"}));
  (void)r.string_or("description", "");
  MultibodyParams m;
  detail::read_params(r, multibody_spec(), m);
  // The rules between this block's values and the vehicle's own.
  if (2.0 * m.bogie_mass_kg >= p.empty_mass_kg) {
    r.fail("bogie_mass_kg.value", "two bogies must weigh less than empty_mass_kg (" +
                                      number_text(p.empty_mass_kg) + "), got 2 x " +
                                      number_text(m.bogie_mass_kg));
  }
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
  if (m.running_tyre_half_spacing_m > m.beam_half_width_m) {
    r.fail("running_tyre_half_spacing_m.value",
           "the running tyres must stand on the beam: must be <= beam_half_width_m (" +
               number_text(m.beam_half_width_m) + "), got " +
               number_text(m.running_tyre_half_spacing_m));
  }
  if (m.stabilizing_wheel_height_m >= m.guide_wheel_height_m) {
    r.fail("stabilizing_wheel_height_m.value",
           "the stabilizing wheels run below the guide wheels: must be < guide_wheel_height_m (" +
               number_text(m.guide_wheel_height_m) + "), got " +
               number_text(m.stabilizing_wheel_height_m));
  }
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
