# Passenger car front axle with a passenger car tyre.
# Source: J.W.L.H. Maas, "A Comparison of Dynamic Tyre Models for Vehicle Shimmy Stability
# Analysis", MSc thesis, TU Eindhoven, 2009: tyre table 3.1, front axle table 4.1, the
# chapter 4 set-up (damping and offsets zero, sec. 4.5) at V = 25 m/s (fig. 4.7).
name: Passenger car front axle (Maas 2009, tables 3.1 and 4.1)
speed: 25.0                      # V [m/s], fig. 4.7 and sec. 4.6

axle:
  mass: 20.0                     # m_a [kg], half the axle mass, table 4.1
  lateral_stiffness: 1.40e6      # c_ay [N/m], table 4.1
  lateral_damping: 0.0           # k_ay [N s/m], table 4.1 (460 in fig. 4.10)
  yaw_stiffness: 1.91e4          # c_apsi [N m/rad], table 4.1
  yaw_damping: 0.0               # k_apsi [N m s/rad], table 4.1 (6.8 in fig. 4.11)
  caster_deg: 6.46               # epsilon [deg], table 4.1
  steering_axis_offset: 0.0      # n [m], table 4.1 (0.0311 in fig. 4.12)

rim:                             # rim with brakes and hub, table 4.1 (not table 3.1)
  mass: 15.0                     # m_r [kg], table 4.1
  cg_offset: 0.0                 # q [m], table 4.1 (0.03 in fig. 4.13)
  yaw_inertia: 0.375             # I_rpsi [kg m^2], table 4.1 (x and z axes)
  camber_inertia: 0.375          # I_rgamma [kg m^2], table 4.1 (x and z axes)
  spin_inertia: 0.75             # I_romega [kg m^2], table 4.1

tyre:
  loaded_radius: 0.280           # R [m], table 3.1
  effective_radius: 0.300        # R_e [m], table 3.1
  half_contact_length: 4.88e-2   # a = sigma_c [m], table 3.1
  relaxation_length: 0.4833      # sigma [m], sec. 3.1 (table 3.1 by eq. 2.43: 0.4832, README)
  cornering_stiffness: 6.70e4    # C_Falpha [N/rad], table 3.1
  pneumatic_trail: 3.00e-2       # t_p [m], table 3.1
  turn_slip_force_stiffness: 8.80e2    # C_cFphi [N s/rad], table 3.1
  turn_slip_moment_stiffness: 1.77e2   # C_cMphi [N m s/rad], table 3.1
  pade_order: 2                  # Kluiters' second order Pade filter, eq. 2.16
  belt:
    mass: 7.64                   # m_b [kg], table 3.1
    yaw_inertia: 3.21e-1         # I_bpsi [kg m^2], table 3.1
    camber_inertia: 3.21e-1      # I_bgamma [kg m^2], table 3.1
    spin_inertia: 6.61e-1        # I_bomega [kg m^2], table 3.1
    lateral_stiffness: 6.39e5    # c_by [N/m], table 3.1
    lateral_damping: 7.68e1      # k_by [N s/m], table 3.1
    yaw_stiffness: 2.02e4        # c_bpsi [N m/rad], table 3.1
    yaw_damping: 4.00            # k_bpsi [N m s/rad], table 3.1
    camber_stiffness: 2.02e4     # c_bgamma [N m/rad], table 3.1
    camber_damping: 4.00         # k_bgamma [N m s/rad], table 3.1
  contact_patch:
    mass: 1.00                   # m_c [kg], table 3.1
    yaw_inertia: 1.00e-2         # I_cpsi [kg m^2], table 3.1
    lateral_stiffness: 8.00e5    # c_cy [N/m], table 3.1
    lateral_damping: 1.00e2      # k_cy [N s/m], table 3.1
    yaw_stiffness: 1.00e4        # c_cpsi [N m/rad], table 3.1
    yaw_damping: 3.00            # k_cpsi [N m s/rad], table 3.1
