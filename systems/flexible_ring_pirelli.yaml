# Pirelli passenger car tyre as an in-plane flexible ring on an elastic foundation.
# Source: I. La Paglia, L. Rapino, F. Ripamonti, R. Corradi, S. Baro, "An in-plane flexible
# ring model for the analysis of the free and forced response of a rolling tyre", Politecnico
# di Milano / Pirelli: table 1 (identified from the modal test of sec. 3) and sec. 4.2. The
# paper gives no radius, width or pressure; they are chosen or fitted below, and so is the
# wheel, which the modal test clamps (sec. 3, fig. 2: "screwed to the supporting structure").
name: Pirelli passenger tyre, in-plane flexible ring (La Paglia et al., table 1)
angular_speed: 67.3              # Omega [rad/s], 80 km/h, the rotating case of sec. 4.1-4.2
harmonics: 32                    # N, n = 0..N: the inertance at 100 deg within 0.05 % of N = 100

ring:
  # a [m], chosen: 80 km/h = 22.22 m/s at 67.3 rad/s (sec. 4.1) is a rolling radius of
  # 0.330 m; the belt's mean radius lies about 10 mm (the tread) inside it.
  mean_radius: 0.32
  # b [m], chosen: the belt width of a 225-section tyre (about 0.8 x 225 mm); it sets the
  # ring's mass, 2 pi a b rho h = 7.1 kg, and the point loads, not the ring's frequencies.
  width: 0.18
  mass_per_area: 19.69           # rho h [kg/m^2], table 1
  axial_stiffness: 2.52e7        # K [N/m], table 1
  bending_stiffness: 7.45        # D [N m], table 1
  loss_factor: 2.5e-2            # eta [-], E' = E (1 + i eta), sec. 4.2
  # p0 [Pa], fitted: the only value here that moves f_3 much, solved so that the rest
  # frequency of n = 3 is the paper's f_3 = 125 Hz (sec. 4.1, fig. 4b): 2.05 bar, a usual
  # test pressure. f_3 hardly depends on a (at p0 = 2.2 bar: 126.8 Hz at a = 0.32 m,
  # 125 Hz only at 0.343 m), so a is chosen and p0 fitted.
  pressure: 2.0455e5

foundation:
  radial_stiffness: 8.27e6       # k_r [N/m^3], table 1
  circumferential_stiffness: 6.56e5    # k_theta [N/m^3], table 1
  # c_r, c_theta [N s/m^3], sec. 4.2, which prints 1.9 10^-3 and 1.5 10^-3: as printed they
  # give damping ratios of 1e-7 (none), which cannot match the measured inertance as the
  # paper reports (fig. 7a) nor "couple the modes" (sec. 4.2). Read as 10^3 (the exponent's
  # sign lost): damping ratios of 9 % (n = 1) to 4 % (n = 6), usual for tyre radial modes.
  # --set foundation.radial_damping=1.9e-3 gives the value as printed.
  radial_damping: 1.9e3
  circumferential_damping: 1.5e3

wheel:
  support: clamped               # as in the modal test (sec. 3); "free": x_w, z_w, theta_w
  mass: 11.0                     # m_w [kg], chosen: an 18-inch alloy wheel (not in the paper)
  spin_inertia: 0.45             # I_w [kg m^2], chosen: the same wheel (not in the paper)
