# The robustness suite (issue 10): the paper's Fig. 5 scenario, the kerb-side parked cars and
# the pedestrians crossing at the zebra (the one scenario where the ego brakes hard) on a car
# that is not the MPC's own model. Every scenario runs under every perturbation, nominal
# and biasing on the same seed; the report's robustness table (report.md, summary.json
# `robustness`) gives per perturbation the clearance, tube violation, oscillation (sign changes
# of e and u per 10 s after the first 5 s) and comfort. Format: docs/suites.md, "Perturbations".
#   clearance suite scenarios/robustness_suite.yaml --out results/robustness
# 3 scenarios × 16 perturbations × nominal/biasing = 96 runs.
version: 1
name: robustness
description: Fig. 5, parked cars and a zebra crossing under steering delay, lag mismatch, a dynamic single-track car, longitudinal dynamics and sensing noise
scenarios:
  - two_pedestrians.yaml
  - parked_cars.yaml
  - crossing_pedestrian.yaml
perturbations:
  # The MPC's own car: the reference row (the scenarios as they are).
  - {name: ideal}
  # Unmodelled steering dead time, without and with the controller's delay compensation.
  - {name: delay_0.1, plant: {actuator: {steer_delay: 0.1}}}
  - {name: delay_0.1_comp, plant: {actuator: {steer_delay: 0.1}}, controller: {delay_compensation: 0.1}}
  - {name: delay_0.2, plant: {actuator: {steer_delay: 0.2}}}
  - {name: delay_0.2_comp, plant: {actuator: {steer_delay: 0.2}}, controller: {delay_compensation: 0.2}}
  # The steering lags twice as much as the MPC believes (τ 0.5 s against 0.25 s).
  - {name: tau_x2, plant: {actuator: {tau: 0.5}}}
  # The dynamic single-track car (linear tyres, Renault Zoe-class parameters) at 8 and 13.9 m/s.
  - {name: dynamic_8, plant: {model: dynamic_bicycle}}
  - name: dynamic_13.9
    ego: {start_speed: 13.9, target_speed: 13.9}
    plant: {model: dynamic_bicycle}
  # The same car at 13.9 m/s with the controller matched to it (docs/scenario_format.md,
  # "Matching the controller to the car"): the steering adds the understeer feedforward, and the
  # MPC's curvature lag is the car's measured 63 % rise time, 0.38 s (its actuator: 0.25 s).
  - name: dynamic_13.9_matched
    ego: {start_speed: 13.9, target_speed: 13.9}
    plant: {model: dynamic_bicycle, actuator: {tau: 0.25, understeer_gradient: 0.00416}}
    controller: {vehicle: {tau: 0.38}}
  # The speed as a state of the car: first-order speed loop, acceleration and jerk limits.
  - {name: longitudinal, plant: {longitudinal: {enabled: true}}}
  # Sensing noise: the issue's pose noise (2 cm, 0.2°, κ 5e-4) with speed and agent noise, and
  # a coarser level with 0.1 s of perception latency.
  - name: noise_low
    sensing: {position_noise: 0.02, heading_noise: 0.0035, curvature_noise: 0.0005, speed_noise: 0.05,
              agent_position_noise: 0.05, agent_velocity_noise: 0.1}
  # The same σ as a state estimator's error: correlated over 0.5 s instead of white.
  - name: noise_correlated
    sensing: {position_noise: 0.02, heading_noise: 0.0035, curvature_noise: 0.0005, speed_noise: 0.05,
              agent_position_noise: 0.05, agent_velocity_noise: 0.1, noise_correlation_time: 0.5}
  - name: noise_high
    sensing: {position_noise: 0.05, heading_noise: 0.0087, curvature_noise: 0.001, speed_noise: 0.1,
              agent_position_noise: 0.15, agent_velocity_noise: 0.3, latency: 0.1}
  # A car: dynamic single-track, speed dynamics, 0.1 s steering delay (compensated) and the
  # low sensing noise, at the street's limit.
  - name: car
    ego: {start_speed: 13.9, target_speed: 13.9}
    plant: {model: dynamic_bicycle, actuator: {steer_delay: 0.1}, longitudinal: {enabled: true}}
    controller: {delay_compensation: 0.1}
    sensing: {position_noise: 0.02, heading_noise: 0.0035, curvature_noise: 0.0005, speed_noise: 0.05,
              agent_position_noise: 0.05, agent_velocity_noise: 0.1}
  - name: car_8
    plant: {model: dynamic_bicycle, actuator: {steer_delay: 0.1}, longitudinal: {enabled: true}}
    controller: {delay_compensation: 0.1}
    sensing: {position_noise: 0.02, heading_noise: 0.0035, curvature_noise: 0.0005, speed_noise: 0.05,
              agent_position_noise: 0.05, agent_velocity_noise: 0.1}
  # `car` with the controller matched to the car as in dynamic_13.9_matched (the 0.1 s dead
  # time stays with the delay compensation).
  - name: car_matched
    ego: {start_speed: 13.9, target_speed: 13.9}
    plant: {model: dynamic_bicycle, actuator: {steer_delay: 0.1, tau: 0.25, understeer_gradient: 0.00416},
            longitudinal: {enabled: true}}
    controller: {delay_compensation: 0.1, vehicle: {tau: 0.38}}
    sensing: {position_noise: 0.02, heading_noise: 0.0035, curvature_noise: 0.0005, speed_noise: 0.05,
              agent_position_noise: 0.05, agent_velocity_noise: 0.1}
