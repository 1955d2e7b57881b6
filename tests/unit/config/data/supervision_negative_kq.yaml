# Bad fixture: Kq < 0
# parameter is {value: <number>, source: <text>} (docs/configuration.md). The paper
# gives no values: each is an estimate and says how it was reasoned.
description: "Default ATS: Kq 0.15, hold 60 s, judged every 10 s, C_ref 1000 passengers/h"

adjustment_coefficient:
  value: -0.15
  source: "estimate: Kq of Eq. 1 (the paper gives none); one vehicle's share of Kc is 0.209 with the values below, less than 2 Kq = 0.30, so some fleet size always lies within Kq of any Kp (the rule cannot swing between two sizes), and a forecast change of less than 0.15 (150 passengers/h) moves no vehicle"
hold_s:
  value: 60
  source: "estimate: minimum time between two adjustments of one direction; longer than a joining manoeuvre at a station (under 20 s) and the opening of a leaver's gap (some tens of seconds), so the fleet has settled before the ATS adjusts it again"
evaluation_interval_s:
  value: 10
  source: "estimate: the ATS judges each direction every 10 s of simulated time and at every new forecast; forecasts cover 15 minutes, so 10 s loses nothing"
command_lead_s:
  value: 2
  source: "estimate: an order takes effect 2 s of simulated time after the judgment; long enough for the ATS (which only follows the lock-step) to publish it before the vehicles reach that step, short against a manoeuvre of a minute; the VOBCs wait at that step for the ATS's marker (docs/design.md)"
reference_capacity_pph:
  value: 1000
  source: "estimate: C_ref, the one-way flow [passengers/h] a coefficient of 1 stands for (the paper says only that Kc and Kp are proportional to capacity and flow): 1000 passengers/h, about five short vehicles in service on the reference line; Kp = forecast flow / 1000"
vehicle_capacity_pax:
  value: 115
  source: "data/vehicles/straddle_short.yaml max_payload_kg 8000 at 70 kg per passenger (seats plus 6 standing per m2 on about 17 m2)"
cycle_time_s:
  value: 1980
  source: "estimate: one round trip of a vehicle on the reference line, A-D and back (2 x 5 km at about 11 m/s average between stops = 910 s, 6 dwells of 30 s, 2 turnbacks of 180 s): 33 min; a vehicle in service offers vehicle_capacity_pax x 3600 / cycle_time_s = 209 passengers per hour and direction, Kc 0.209 per vehicle"
ats_cycle_s:
  value: 1
  source: "estimate: the ATS's cycle (data/supervision/ats_default.yaml)"
