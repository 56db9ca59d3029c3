# 18x5.5 type VII aircraft tyre, 3100 lb vertical load, 105 psi, on a freely castered
# tyre test machine (pivot moving at V, wheel at trail L behind it).
# Source: R.L. Collins, "Theories on the Mechanics of Tires and Their Applications to Shimmy
# Analysis", J. Aircraft, 1971, table 1 (converted to SI: 1 lb = 4.44822 N, 1 in = 0.0254 m).
# Collins gives neither the machine's inertia I nor its pivot damping C_D (estimated in his
# ref. 1 from friction tests): the values below are chosen, see the comments.
name: Collins 18x5.5 tyre, 3100 lb (castered wheel test machine)
speed: 20.0                        # V [m/s], a mid-range speed of figs 5-7

machine:
  trail: 0.15                      # L [m], about 6 in., inside the range of figs 5-7
  inertia: 2.0                     # I [kg m^2], chosen: about 17.7 lb in s^2 for frame and
                                   # wheel (15 kg wheel, 0.3 m radius of gyration, and frame)
  pivot_damping: 5.0               # C_D [N m s/rad], chosen: about 44 in lb s/rad, light
                                   # bearing friction

tyre:
  lateral_stiffness: 282830       # k_1 [N/m] = 1615 lb/in
  lateral_damping: 1558.63          # c_L [N s/m] = 8.9 lb s/in
  torsional_stiffness: 4496.8       # mu_1 [N m/rad] = 39800 in lb/rad
  yaw_coefficient: 1.68607e-05      # c [rad/N] = 7.5e-05 rad/lb (the text's 1.34e-4 gives
                                   # de Carbon's 4 in.; table 1, used here, gives 3.5 in.)
  time_constant: 0              # c_1,0 [s]; c_1 = 0.011 V x 1e-4 s, V in in/s
  time_constant_per_speed: 4.33071e-05   # c_1,v [s^2/m] = 1.1e-06 s per in/s
  half_contact_length: 0.07366     # h [m] = 2.9 in. (75 % of the static half footprint)
  pade_order: 2                    # stretched string delay 2h/V by a Pade approximant
