# Passenger car tyre on the tyre test rig, with the rigid ring parameters BEFORE the
# optimization of thesis appendix C: table C.1, column "original value" (Maurice 2000).
# Source: J.W.L.H. Maas, "A Comparison of Dynamic Tyre Models for Vehicle Shimmy Stability
# Analysis", MSc thesis, TU Eindhoven, 2009, table C.1; the values the table leaves out
# (C_Falpha, sigma, the axle) as in passenger_car_tyre.yaml (table 3.1). The starting point
# of `shimmy-drake fit --preset table_c1` (examples/identify_rigid_ring.py). The wheel totals
# of eq. C.2 hold: m_r + m_b = 9.3 kg, I_rpsi + I_bpsi = 0.391 kg m^2, I_romega + I_bomega
# = 0.736 kg m^2.
name: Passenger car tyre on the test rig, before appendix C (Maas 2009, table C.1)
speed: 25.56                     # V [m/s], 92 km/h, figs 3.6, 3.9, 3.10

axle:
  mass: 20.0                     # m_a [kg], half the axle mass, table 4.1
  lateral_stiffness: 1.40e6      # c_ay [N/m], table 4.1
  lateral_damping: 0.0           # k_ay [N s/m], table 4.1 (460 in fig. 4.10)
  yaw_stiffness: 1.91e4          # c_apsi [N m/rad], table 4.1
  yaw_damping: 0.0               # k_apsi [N m s/rad], table 4.1 (6.8 in fig. 4.11)
  caster_deg: 6.46               # epsilon [deg], table 4.1
  steering_axis_offset: 0.0      # n [m], table 4.1 (0.0311 in fig. 4.12)

rim:                             # part of the tyre fixed to the rim, table C.1
  mass: 2.20                     # m_r [kg], table C.1
  cg_offset: 0.0                 # q [m]
  yaw_inertia: 6.50e-2           # I_rpsi [kg m^2], table C.1
  camber_inertia: 6.50e-2        # I_rgamma [kg m^2], table C.1
  spin_inertia: 1.00e-1          # I_romega [kg m^2], table C.1

tyre:
  loaded_radius: 0.280           # R [m], table 3.1
  effective_radius: 0.300        # R_e [m], table 3.1
  half_contact_length: 6.50e-2   # a = sigma_c [m], table C.1
  relaxation_length: 0.4833      # sigma [m], sec. 3.1 (table 3.1 by eq. 2.43: 0.4832, README)
  cornering_stiffness: 6.70e4    # C_Falpha [N/rad], table 3.1
  pneumatic_trail: 3.00e-2       # t_p [m], table 3.1
  turn_slip_force_stiffness: 8.80e2    # C_cFphi [N s/rad], table 3.1
  turn_slip_moment_stiffness: 1.77e2   # C_cMphi [N m s/rad], table 3.1
  pade_order: 2                  # Kluiters' second order Pade filter, eq. 2.16
  belt:
    mass: 7.10                   # m_b [kg], table C.1
    yaw_inertia: 3.26e-1         # I_bpsi [kg m^2], table C.1
    camber_inertia: 3.26e-1      # I_bgamma [kg m^2], table C.1
    spin_inertia: 6.36e-1        # I_bomega [kg m^2], table C.1
    lateral_stiffness: 5.11e5    # c_by [N/m], table C.1
    lateral_damping: 3.12e2      # k_by [N s/m], table C.1
    yaw_stiffness: 2.55e4        # c_bpsi [N m/rad], table C.1
    yaw_damping: 4.00            # k_bpsi [N m s/rad], table C.1
    camber_stiffness: 2.55e4     # c_bgamma [N m/rad], table C.1
    camber_damping: 4.00         # k_bgamma [N m s/rad], table C.1
  contact_patch:
    mass: 1.00                   # m_c [kg], table 3.1
    yaw_inertia: 1.00e-2         # I_cpsi [kg m^2], table 3.1
    lateral_stiffness: 8.00e5    # c_cy [N/m], table 3.1
    lateral_damping: 1.00e2      # k_cy [N s/m], table 3.1
    yaw_stiffness: 1.00e4        # c_cpsi [N m/rad], table 3.1
    yaw_damping: 3.00            # k_cpsi [N m s/rad], table 3.1
