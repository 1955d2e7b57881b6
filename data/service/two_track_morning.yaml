# Service plan of a weekday morning, 06:00-09:00, on the two-track line
# (data/lines/two_track_line.yaml). Format: docs/configuration.md ("Service plan").
# Every value is {value: <number>, source: <text>}; times are of the day [s], 06:00 =
# 21600. The paper gives no timetable: each value is an estimate and says how it was
# reasoned. Round trip on this line (circuit 6080 m, 8 stops): about 6080 m at about
# 9 m/s average between stops (675 s) plus 8 dwells of 30 s = about 915 s.
description: "Weekday morning on the two-track line: 6-min headway, 3-min peak 07:00-08:30, 5-min after"

day_start_s: {value: 21600, source: "the run's t = 0 is 06:00, the start of the first band"}
kc_window_s: {value: 900, source: "estimate: Kc from the service run counts the units of the last 15 minutes, the period a forecast Kp covers (the paper's Section 2), so Kc and Kp are on one time base; at the peak headway of 180 s that is 5 units"}
seated_pax: {value: 12, source: "estimate: longitudinal seats on a 13.5 m car with 2 door pairs, about 12 (data/vehicles/straddle_short.yaml's max_payload_kg counts seats plus 6 standing per m2 on about 17 m2 at 70 kg)"}
standing_pax: {value: 102, source: "6 standing passengers per m2 on about 17 m2 of floor (data/vehicles/straddle_short.yaml, max_payload_kg); 6 per m2 is a common design standing density for metro cars; 114 x 70 kg = 7980 kg, within the 8000 kg payload"}
doors_per_vehicle: {value: 2, source: "estimate: two double doors on the platform side of a 13.5 m car"}
door_flow_pax_per_s: {value: 0.6, source: "estimate after TCRP Report 165 (Transit Capacity and Quality of Service Manual, 3rd ed., 2013), rail passenger service times of about 1.4-2.0 s per passenger per door channel: 0.6 passengers/s through one double door used one way at a time (1.7 s per passenger)"}
door_overhead_s: {value: 8, source: "estimate: door opening (about 3 s) and warning and closing (about 5 s), the dead time of a stop beyond the passengers' flow (TCRP Report 165 gives 2-5 s for door opening and closing alone)"}
mass_per_passenger_kg: {value: 70, source: "EN 15663 design mass per passenger, 70-80 kg; 70 kg as in data/vehicles/straddle_short.yaml (max_payload_kg)"}

# Up: first departure from A at 06:00, last at 08:50; down: from D 3 min later.
up:
  first_departure_s: {value: 21600, source: "estimate: service starts at 06:00"}
  last_departure_s: {value: 31800, source: "estimate: 08:50, the last departure of the plan that completes its trip by 09:00 (a trip A-D takes about 5 min)"}
  fleet_at_start: {value: 3, source: "estimate: ceil(915 s round trip / 360 s headway) = 3 units of one vehicle at 06:00; the peak (180 s) needs 6 vehicles in a direction's worth, added from the depot as demand rises"}
down:
  first_departure_s: {value: 21780, source: "estimate: 06:03, half a headway after the first up departure so that the units alternate on the circuit"}
  last_departure_s: {value: 31980, source: "estimate: 08:53, half a headway after the last up departure"}
  fleet_at_start: {value: 2, source: "estimate: the down direction is the counter-peak in the morning (scenarios/forecasts/morning_peak.csv), 2 units at 06:00"}

# Bands, contiguous: early, peak, after the peak. Dwell bounds around the line file's
# scheduled dwell of 30 s; the peak allows longer stops for the crowds.
bands:
  - id: early
    start_s: 21600
    end_s: 25200
    source: "06:00-07:00, before the peak"
    up:
      headway_s: {value: 360, source: "estimate: 6 min, a common off-peak metro headway"}
      dwell_min_s: {value: 20, source: "estimate: the shortest stop, doors open and close (8 s) with some boarding"}
      dwell_max_s: {value: 40, source: "estimate: the line file's 30 s dwell plus 10 s of regulation margin"}
    down:
      headway_s: {value: 360, source: "estimate: as up"}
      dwell_min_s: {value: 20, source: "estimate: as up"}
      dwell_max_s: {value: 40, source: "estimate: as up"}
  - id: peak
    start_s: 25200
    end_s: 30600
    source: "07:00-08:30, the morning peak (the forecast's peak near 08:00)"
    up:
      headway_s: {value: 180, source: "estimate: 3 min in the peak direction, 20 units/h x 114 passengers = 2280 passengers/h, above the forecast peak flow"}
      dwell_min_s: {value: 20, source: "estimate: as in the early band"}
      dwell_max_s: {value: 50, source: "estimate: longer stops for peak crowds (a full car's 114 passengers through 2 doors at 0.6/s take 95 s; boarding stops at the bound)"}
    down:
      headway_s: {value: 300, source: "estimate: 5 min in the counter-peak direction"}
      dwell_min_s: {value: 20, source: "estimate: as up"}
      dwell_max_s: {value: 40, source: "estimate: as in the early band"}
  - id: after_peak
    start_s: 30600
    end_s: 32400
    source: "08:30-09:00, the peak falls off"
    up:
      headway_s: {value: 300, source: "estimate: 5 min"}
      dwell_min_s: {value: 20, source: "estimate: as in the early band"}
      dwell_max_s: {value: 40, source: "estimate: as in the early band"}
    down:
      headway_s: {value: 300, source: "estimate: 5 min"}
      dwell_min_s: {value: 20, source: "estimate: as in the early band"}
      dwell_max_s: {value: 40, source: "estimate: as in the early band"}

# Station weights per platform (the line's expanded ids): arrivals are the platform's
# share of its direction's flow; alighting weights split those on board over the
# stations ahead (all alight at the last). Estimates of a morning: homes near A and B,
# the centre at C, offices at Docklands (D); the down direction carries the reverse,
# smaller flows (its Kp in morning_peak.csv).
stations:
  - {id: A-up, arrival_weight: {value: 4, source: "estimate: Airport, terminus and park-and-ride, the largest morning origin"}, alighting_weight: {value: 0, source: "first station of the direction: nobody alights"}}
  - {id: B-up, arrival_weight: {value: 3, source: "estimate: Bridge, residential"}, alighting_weight: {value: 1, source: "estimate: few morning destinations"}}
  - {id: C-up, arrival_weight: {value: 2, source: "estimate: Central, interchange"}, alighting_weight: {value: 3, source: "estimate: the centre"}}
  - {id: D-up, arrival_weight: {value: 0, source: "last station of the direction: nobody boards to ride on"}, alighting_weight: {value: 4, source: "estimate: Docklands offices, all who are left alight"}}
  - {id: D-down, arrival_weight: {value: 2, source: "estimate: Docklands, few morning origins"}, alighting_weight: {value: 0, source: "first station of the direction"}}
  - {id: C-down, arrival_weight: {value: 3, source: "estimate: Central, interchange"}, alighting_weight: {value: 2, source: "estimate: the centre"}}
  - {id: B-down, arrival_weight: {value: 1, source: "estimate: Bridge"}, alighting_weight: {value: 2, source: "estimate: Bridge"}}
  - {id: A-down, arrival_weight: {value: 0, source: "last station of the direction"}, alighting_weight: {value: 3, source: "estimate: Airport, all who are left alight"}}
