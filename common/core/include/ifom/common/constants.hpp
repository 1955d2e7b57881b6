// Constants that several components share, each defined once with its meaning.
#pragma once

namespace ifom {

// Below this speed a vehicle stands [m/s]: the ATS's train describer (arrivals and
// departures) and parking of leavers, the VOBC's release of a latched emergency brake,
// the report's standstill phase of a formation. Estimate: well under what the plant's
// odometry resolves in a 10 ms step, above the integrator's residual creep.
inline constexpr double kStandstillSpeed_mps = 0.01;

} // namespace ifom
