# Tolerance Monte Carlo of the passenger car front axle with the rigid ring tyre and a soft
# (worn) steering linkage: production scatter of caster and steering stiffness, tyre
# scatter of cornering stiffness and pneumatic trail (correlated: both grow with the
# contact length). Tyre and axle otherwise as thesis tables 3.1 and 4.1
# (systems/passenger_car.yaml); the scatter is illustrative. With the rigid ring tyre the
# axle is unstable at low yaw stiffness and large caster between about 15 and 35 m/s.
#
#   shimmy-drake study examples/tolerance_study.yaml                 # embedded LocalCluster
#   shimmy-drake study examples/tolerance_study.yaml --scheduler tcp://127.0.0.1:8786
system: passenger_car
tyre: rigid_ring
speeds: [10, 17.5, 25, 32.5, 40]         # V [m/s]
monte_carlo:
  samples: 2000
  seed: 1
  chunk: 250                             # samples per task and per chunk file
  parameters:
    axle.caster_deg: {distribution: normal, mean: 6.46, std: 1.5}            # eps [deg]
    axle.yaw_stiffness: {distribution: uniform, low: 5.0e+3, high: 1.5e+4}    # c_apsi [N m/rad]
    tyre.cornering_stiffness: {distribution: lognormal, mean: 6.70e+4, std: 3.4e+3}  # 5 %
    tyre.pneumatic_trail: {distribution: truncated, mean: 0.030, std: 0.005,
                           low: 0.020, high: 0.040}                           # t_p [m]
  correlations:
    - {keys: [tyre.cornering_stiffness, tyre.pneumatic_trail], coefficient: 0.5}
