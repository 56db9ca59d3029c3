# Truck front axle with a truck tyre at a vertical load of 3550 kg.
# Source: J.W.L.H. Maas, "A Comparison of Dynamic Tyre Models for Vehicle Shimmy Stability
# Analysis", MSc thesis, TU Eindhoven, 2009: tyre table 5.1, front axle table 5.2, V = 25 m/s
# (sec. 5.2). The thesis gives no relaxation length for the truck tyre: it is derived from
# the rigid ring stiffnesses by eq. 2.41-2.44: sigma = 0.4053 m (parameters/derived.py).
name: Truck front axle (Maas 2009, tables 5.1 and 5.2)
speed: 25.0                      # V [m/s], sec. 5.2

axle:
  mass: 91.0                     # m_a [kg], half the axle mass, table 5.2
  lateral_stiffness: 3.57e6      # c_ay [N/m], table 5.2
  lateral_damping: 0.0           # k_ay [N s/m], table 5.2
  yaw_stiffness: 1.20e5          # c_apsi [N m/rad], table 5.2
  yaw_damping: 0.0               # k_apsi [N m s/rad], table 5.2
  caster_deg: 3.50               # epsilon [deg], table 5.2
  steering_axis_offset: -1.90e-2 # n [m], table 5.2

rim:
  mass: 232.0                    # m_r [kg], table 5.2
  cg_offset: -1.31e-2            # q [m], table 5.2
  yaw_inertia: 8.69              # I_rpsi [kg m^2], table 5.2 (x and z axes)
  camber_inertia: 8.69           # I_rgamma [kg m^2], table 5.2 (x and z axes)
  spin_inertia: 9.10             # I_romega [kg m^2], table 5.2

tyre:
  loaded_radius: 0.516           # R [m], table 5.1
  effective_radius: 0.533        # R_e [m], table 5.1
  half_contact_length: 0.116     # a = sigma_c [m], table 5.1
  cornering_stiffness: 2.12e5    # C_Falpha [N/rad], table 5.1
  pneumatic_trail: 4.02e-2       # t_p [m], table 5.1
  turn_slip_force_stiffness: 8.00e3    # C_cFphi [N s/rad], table 5.1
  turn_slip_moment_stiffness: 6.25e2   # C_cMphi [N m s/rad], table 5.1
  pade_order: 2                  # Kluiters' second order Pade filter, eq. 2.16
  belt:
    mass: 47.0                   # m_b [kg], table 5.1
    yaw_inertia: 5.61            # I_bpsi [kg m^2], table 5.1
    camber_inertia: 5.61         # I_bgamma [kg m^2], table 5.1
    spin_inertia: 10.1           # I_bomega [kg m^2], table 5.1
    lateral_stiffness: 2.68e6    # c_by [N/m], table 5.1
    lateral_damping: 6.43e2      # k_by [N s/m], table 5.1
    yaw_stiffness: 3.24e5        # c_bpsi [N m/rad], table 5.1
    yaw_damping: 7.24e1          # k_bpsi [N m s/rad], table 5.1
    camber_stiffness: 3.24e5     # c_bgamma [N m/rad], table 5.1
    camber_damping: 7.24e1       # k_bgamma [N m s/rad], table 5.1
  contact_patch:
    mass: 1.00                   # m_c [kg], table 5.1
    yaw_inertia: 1.00e-2         # I_cpsi [kg m^2], table 5.1
    lateral_stiffness: 3.36e6    # c_cy [N/m], table 5.1
    lateral_damping: 2.06e2      # k_cy [N s/m], table 5.1
    yaw_stiffness: 4.10e4        # c_cpsi [N m/rad], table 5.1
    yaw_damping: 5.43e1          # k_cpsi [N m s/rad], table 5.1
