# The default controller with the followers on the constant-time-gap CACC of Ploeg,
# Scheepers, van Nunen, van de Wouw and Nijmeijer, "Design and experimental evaluation of
# cooperative adaptive cruise control", IEEE ITSC 2011 (follower_law: ploeg_cacc;
# docs/equations.md, "Formation follower: ploeg_cacc"). Named per vehicle by the followers
# of scenarios/three_vehicle_ifom_cacc.yaml. Only follower_law, time_gap_s and the cacc_*
# keys differ from vobc_default.yaml; the protection (Eq. 9-10, speed limits, authority)
# is the same. Layout: every parameter is {value: <number>, source: <text>}
# (docs/configuration.md).
description: "Default VOBC with Ploeg et al.'s CACC as the follower law"

follower_law: ploeg_cacc # h du/dt = -u + k_p e + k_d de/dt + u_i, e = D_v - (r + h v), jerk limit (vobc/README.md)

max_acceleration_mps2:
  value: 1.0
  source: "estimate: comfort limit a_tmax of Eq. 26 (paper gives no value), cf. metro service practice of about 1.0 m/s2"
max_deceleration_mps2:
  value: 1.0
  source: "estimate: comfort limit a_bmax of Eq. 26 (paper gives no value), cf. metro service practice of about 1.0 m/s2"
max_jerk_mps3:
  value: 0.6
  source: "paper Eq. 12 limit 0.75 m/s3, used with margin: the plant's brake idle time and resistance steps at curve and gradient boundaries add jerk the controller does not command"
speed_gain_per_s:
  value: 0.8
  source: "estimate: speed error of 1 m/s asks 0.8 m/s2; time constant 1.25 s, well above the 0.01 s period and the 0.3 s brake idle time"
limit_margin_mps:
  value: 0.5
  source: "estimate: ATO target 0.5 m/s under each permitted speed so tracking error stays below the limit"
overspeed_eb_margin_mps:
  value: 1.5
  source: "estimate: emergency brake when 1.5 m/s over the permitted speed, above the ATO margin plus tracking error"
stopping_deceleration_mps2:
  value: 0.7
  source: "estimate: station braking curve below a_bmax and the service brake, leaves room for grade and load"
stop_hold_speed_mps:
  value: 0.05
  source: "estimate: below 0.05 m/s within the stopping window the vehicle holds its brake"
apf_k1_mps2:
  value: 0.5
  source: "estimate: position gain of Eq. 23 (paper gives no value, reference [7]); 0.5 m/s2 at saturation, gap errors of a few metres give a gentle response"
apf_k2_mps2:
  value: 1.0
  source: "estimate: speed gain of Eq. 23; with k1 + k2 above a_bmax the field can demand full comfort deceleration, Eq. 26 then clips it"
apf_feedforward_gain:
  value: 1.0
  source: "design choice (not in the paper): the front vehicle's measured acceleration from V2V is fed forward; Eq. 23 alone, with k1 + k2 bounded, lets the gap open by metres whenever the leader accelerates (docs/equations.md)"
safe_gap_margin_m:
  value: 1.5
  source: "design choice: the reference gap stays 1.5 m above Eq. 9's D_vmin (15 radar noise sigmas of 0.1 m); service brake at half of it"
leader_max_acceleration_mps2:
  value: 0.8
  source: "design choice: a formation leader accelerates at most 0.8 m/s2 so that its followers, bounded by a_tmax = 1.0 (Eq. 26), can still close a gap"
leader_max_deceleration_mps2:
  value: 0.8
  source: "design choice: a formation leader brakes at most 0.8 m/s2; a follower must brake harder than its leader to remove a speed difference, and Eq. 9 allows only about 0.5 m/s of it at 15 m/s with a 9 m gap"
spacing_preview_s:
  value: 5.0
  source: "design choice: 5 s of grades ahead; at k1 = 0.5 m/s2 the follower opens a gap by a few metres in about that time"
standstill_distance_m:
  value: 5.0
  source: "r of Ploeg et al.\'s spacing policy r + h v: vobc_default.yaml\'s d_stop (an estimate there), so that the formation starts at the reference"
time_gap_s:
  value: 0.7
  source: "Ploeg et al. (ITSC 2011): h = 0.7 s in their experiments (as we read the paper); h of the spacing policy r + h v. Above vobc_default.yaml's 0.25 s: the law itself does not look at Eq. 9, and r + h v must stay above D_vmin where the grades under the two vehicles differ (data/lines/reference_line.yaml's vertical curves; docs/evaluation.md)"
safety_margin_m:
  value: 2.0
  source: "paper Section 3.1: L_safe = 2 m"
v2v_timeout_s:
  value: 0.5
  source: "estimate: 50 control periods without a V2V sample means the link is lost"
max_formation_size:
  value: 8
  source: "paper Section 3.1: n = 8"
manoeuvre_speed_difference_mps:
  value: 3.0
  source: "design choice: a joining vehicle closes (a leaving one opens) the gap at most 3 m/s faster (slower) than the vehicle ahead; above the paper's K_v+ < L_safe / t_free = 2 m/s only while the gap is far above the reference, where Eq. 9's room allows it (docs/equations.md, Joining and splitting)"
manoeuvre_acceleration_mps2:
  value: 0.2
  source: "design choice: relative acceleration of a join or split; with a leader's 0.8 m/s2 it keeps the follower within a_tmax = a_bmax = 1.0 m/s2 (Eq. 26)"
manoeuvre_jerk_mps3:
  value: 0.2
  source: "design choice: rate of the relative acceleration of a join or split, well below the 0.6 m/s3 controller jerk so that the leader's own jerk and the reference's add up within it"
cacc_kp_per_s2:
  value: 0.2
  source: "Ploeg et al. (ITSC 2011): k_p = 0.2 s^-2 in their experiments (as we read the paper)"
cacc_kd_per_s:
  value: 0.7
  source: "Ploeg et al. (ITSC 2011): k_d = 0.7 s^-1 in their experiments (as we read the paper); above k_p tau = 0.02"
cacc_actuator_lag_s:
  value: 0.1
  source: "Ploeg et al. (ITSC 2011): tau = 0.1 s, the drive line's time constant they designed for (as we read the paper); only in the check k_d > k_p tau"
