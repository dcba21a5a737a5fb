# Every number and claim the source prints in sections 3.6 and 3.8 (spec section 4), with a kind:
# printed (a number the source prints), statement (a claim without a number of its own).
# Compared in source.py; the note gives the diagnosis of every row that is not reproduced.
- id: s4.01_W1
  quantity: rear load, rider + half vehicle
  unit: N
  value: 1060.0
  where: 3.6, OCR line 1120 ('(56.5 + 50) x 9.81 ~ 1060')
  kind: printed
  depends_on:
  - vehicle
  - constants
  note: 'Reproduced only with g = 10 although 9.81 is printed: (56.5 + 50) x 10 = 1065 N, printed ''~1060''.
    Textbook (g = 9.81): 1044.8 N.'
- id: s4.02_W
  quantity: total static rear-wheel load
  unit: N
  value: 2060.0
  where: 3.6, OCR line 1124
  kind: printed
  depends_on:
  - vehicle
  - constants
  note: 'Reproduced only with g = 10: 1060 + 100 x 10 = 2060 (with the printed 9.81, 1060 + 981 = 2041).
    Textbook: (0.5 (113 + 100) + 100) x 9.81 = 2025.77 N.'
- id: s4.03_m
  quantity: rear mass
  unit: kg
  value: 206.0
  where: 3.8.4
  kind: printed
  depends_on:
  - vehicle
  - constants
  source_error: 'the same g = 10 slip as s4.02: m = 2060/10 = 206 kg; textbook (0.5 (113 + 100) + 100) = 206.5 kg.'
  note: 'Textbook: 206.5 kg.'
- id: s4.04_D_wheel
  quantity: wheel diameter
  unit: mm
  value: 431.8
  where: 3.6, OCR line 1126
  kind: printed
  depends_on:
  - vehicle.wheel_diameter_m
  note: ''
- id: s4.05_u
  quantity: hub velocity at the contact time
  unit: m/s
  value: 8.45
  where: 3.6.1, OCR line 1185
  kind: printed
  depends_on:
  - sudden_bump
  - vehicle.wheel_diameter_m
  note: '|u(t_c = 6 ms)| = 8.5354 m/s on the rigid-wheel arc; |u| = 8.45 is reached at t = 6.067 ms. Probably
    read off Fig. 3.5.'
- id: s4.06_a_sudden
  quantity: acceleration, sudden bump
  unit: m/s^2
  value: 675.0
  where: 3.6.1, OCR line 1192
  kind: printed
  depends_on:
  - sudden_bump
  - vehicle
  note: 'Reproduced only with the source''s error: ''v = u + a t'' combines the horizontal travel speed
    v with the vertical hub speed u, a = (12.5 - 8.45)/0.006. Textbook: a = u(t_c)/t_c = 1422.56 m/s^2.'
- id: s4.07_ma_sudden
  quantity: m a, sudden bump
  unit: N
  value: 139050.0
  where: 3.6.1, OCR line 1199
  kind: printed
  depends_on:
  - sudden_bump
  - vehicle
  note: 'As row s4.06 (206 x 675). Textbook: 206 x 1422.56 = 293 048 N.'
- id: s4.08_F_sudden
  quantity: bump force, sudden bump
  unit: N
  value: 141110.0
  where: 3.6.1, OCR line 1199
  kind: printed
  depends_on:
  - sudden_bump
  - vehicle
  note: 'As row s4.06 (+ 2060 N). Textbook: 295 108 N. The source calls this case the worst case but continues
    with case 2.'
- id: s4.09_omega
  quantity: wheel angular speed v/r
  unit: rad/s
  value: 57.87
  where: 3.6.1, OCR line 1213
  kind: printed
  depends_on:
  - sudden_bump.speed_m_s
  - vehicle.source_wheel_radius_gradual_m
  note: 12.5/0.216 (r rounded to 0.216 m); with r = 0.2159 m, 57.897 rad/s.
- id: s4.10_alpha
  quantity: angular acceleration alpha
  unit: rad/s^2
  value: 1339.57
  where: 3.6.1, OCR line 1221
  kind: printed
  depends_on:
  - gradual_bump
  - sudden_bump.speed_m_s
  - vehicle
  note: 'Reproduced only with the source''s errors: h used where its printed formula has h/2, and theta
    = pi/2 (a quarter turn) unrelated to the 3.7 m bump. Textbook: (h/2)(2 pi v/L)^2 = 22.529 m/s^2, already
    a linear acceleration.'
- id: s4.11_a_gradual
  quantity: acceleration a = r alpha, gradual bump
  unit: m/s^2
  value: 289.35
  where: 3.6.1, OCR line 1225
  kind: printed
  depends_on:
  - gradual_bump
  - sudden_bump.speed_m_s
  - vehicle
  note: 'Reproduced only with the source''s error: h(pi omega/theta)^2 is already a linear acceleration;
    multiplying it by r gives m^2/s^2. Textbook: 22.529 m/s^2 (12.8 times lower).'
- id: s4.12_ma_gradual
  quantity: m a, gradual bump
  unit: N
  value: 59605.72
  where: 3.6.1, OCR line 1227
  kind: printed
  depends_on:
  - gradual_bump
  - sudden_bump.speed_m_s
  - vehicle
  note: 'As row s4.11. Textbook: 206 x 22.529 = 4641.0 N.'
- id: s4.13_F_gradual
  quantity: bump force, gradual bump
  unit: N
  value: 61665.72
  where: 3.6.1, OCR line 1227
  kind: printed
  depends_on:
  - gradual_bump
  - sudden_bump.speed_m_s
  - vehicle
  note: 'As rows s4.10-s4.11. Textbook: 6701.0 N (9.2 times lower).'
- id: s4.14_phi
  quantity: rake angle from horizontal
  unit: deg
  value: 70.0
  where: 3.6.2, OCR line 1242 ('Cos phi = 10/30 ~ 70')
  kind: printed
  depends_on:
  - strut
  note: arccos(1/3) = 70.529 deg, printed rounded to 70.
- id: s4.15_beta
  quantity: strut angle from vertical
  unit: deg
  value: 20.0
  where: 3.6.2, OCR line 1244
  kind: printed
  depends_on:
  - strut
  note: arcsin(1/3) = 19.471 deg; the rounding to 20 deg is carried into row s4.16.
- id: s4.16_F_strut
  quantity: load on the suspension (strut force)
  unit: kN
  value: 180.3
  where: 3.6.2, OCR line 1246
  kind: printed
  depends_on:
  - gradual_bump
  - sudden_bump.speed_m_s
  - vehicle
  - strut
  note: 'Reproduced only with the source''s error: sin used for cos (61 665.72/sin 20 = 180.2985 kN).
    Textbook (local fix, printed F_v): 61 665.72/cos 19.47 = 65.41 kN; fully corrected chain: 7.08 kN.'
- id: s4.17_delta
  quantity: spring deflection at 180.3 kN
  unit: mm
  value: 5.673
  where: 3.6.3, OCR line 1257
  kind: printed
  depends_on:
  - spring.k3_N_per_m3
  - spring.law_exponent_m
  - spring.P_max_N
  note: (180 300/1000)^(1/3) = 5.6494 mm (-0.42 %); origin of the printed digits unknown. 1000 x 5.673^3
    = 182.57 kN.
- id: s4.18_k
  quantity: '''stiffness'' k'
  unit: N/mm
  value: 1000.0
  where: 3.6.3, OCR line 1260
  kind: printed
  depends_on:
  - spring.k3_N_per_m3
  note: 'Reproduced only with the source''s error: k3 = 1000 N/mm^3 of F = k3 delta^3 (confirmed exactly
    by the five diameters), printed with the unit N/mm; read as the printed linear equation, k = 180 300/5.673
    = 31 782 N/mm. Textbook: k3 = 1000 N/mm^3 with its unit; secant rate at 180.3 kN 31 915 N/mm, tangent
    rate 95 746 N/mm.'
- id: s4.19_P_c
  quantity: design buckling load
  unit: kN
  value: 270.45
  where: 3.6.4, OCR line 1284
  kind: printed
  depends_on:
  - rod
  - spring.P_max_N
  note: ''
- id: s4.20_d_rod
  quantity: piston-rod diameter from Euler
  unit: mm
  value: 9.89
  where: 3.6.4, OCR line 1291
  kind: printed
  depends_on:
  - rod
  - spring.P_max_N
  note: 'Not reproducible: d_min = (64 P_c l^2/(C pi^3 E))^(1/4) = 10.199 mm (10.141 mm with C = 2.046);
    9.89 mm would need P_c = 239.2 kN. The adopted 10 mm is below the computed minimum.'
- id: s4.21_D1
  quantity: spring mean diameter D1
  unit: mm
  value: 32.1469
  where: 3.6.5, OCR line 1328
  kind: printed
  depends_on:
  - spring
  note: 'Rule recovered: P_j = linspace(P_min, P_max, 5), k_j = P_j/delta_j (cubic law), D_j = (G d^4/(8
    N k_j))^(1/3). Index C = 2.53, below the manufacturable C >= 4.'
- id: s4.22_D2
  quantity: spring mean diameter D2
  unit: mm
  value: 16.0729
  where: 3.6.5, OCR line 1328
  kind: printed
  depends_on:
  - spring
  note: 'Rule recovered: P_j = linspace(P_min, P_max, 5), k_j = P_j/delta_j (cubic law), D_j = (G d^4/(8
    N k_j))^(1/3). Index C = 1.27, below the manufacturable C >= 4.'
- id: s4.23_D3
  quantity: spring mean diameter D3
  unit: mm
  value: 13.8469
  where: 3.6.5, OCR line 1328
  kind: printed
  depends_on:
  - spring
  note: 'Rule recovered: P_j = linspace(P_min, P_max, 5), k_j = P_j/delta_j (cubic law), D_j = (G d^4/(8
    N k_j))^(1/3). Index C = 1.09, below the manufacturable C >= 4.'
- id: s4.24_D4
  quantity: spring mean diameter D4
  unit: mm
  value: 12.6751
  where: 3.6.5, OCR line 1328
  kind: printed
  depends_on:
  - spring
  note: 'Rule recovered: P_j = linspace(P_min, P_max, 5), k_j = P_j/delta_j (cubic law), D_j = (G d^4/(8
    N k_j))^(1/3). Index C = 1.00, below the manufacturable C >= 4. D < d: negative inner diameter, an
    impossible geometry.'
- id: s4.25_D5
  quantity: spring mean diameter D5
  unit: mm
  value: 11.9002
  where: 3.6.5, OCR line 1328
  kind: printed
  depends_on:
  - spring
  note: 'Rule recovered: P_j = linspace(P_min, P_max, 5), k_j = P_j/delta_j (cubic law), D_j = (G d^4/(8
    N k_j))^(1/3). Index C = 0.94, below the manufacturable C >= 4. D < d: negative inner diameter, an
    impossible geometry.'
- id: s4.26_C_min
  quantity: minimum spring index
  unit: '-'
  value: 0.93
  where: 3.6.5, OCR line 1341
  kind: printed
  depends_on:
  - spring
  note: '11.9002/12.7 = 0.937, printed truncated. Outside the Wahl formula''s validity (C > 1; intended
    4 <= C <= 12): shown and flagged, not a usable number.'
- id: s4.27_K_max
  quantity: maximum Wahl factor
  unit: '-'
  value: 10.0
  where: 3.6.5
  kind: printed
  depends_on:
  - spring
  note: 'Reproduced only with the source''s error: the Wahl formula is invalid for C <= 1; at C = 0.937
    it gives -10.25 (shown here as |K_W| = 10.25); the source drops the sign and takes 10. Textbook: no
    Wahl factor exists for C <= 1 (at a manufacturable C >= 4, K_W <= 1.404).'
- id: s4.28_tau_static
  quantity: static shear stress
  unit: MPa
  value: 338746.9
  where: 3.6.5, OCR line 1350
  kind: printed
  depends_on:
  - spring
  note: 'Reproduced only with the source''s error: K 8 P D/(pi d^2) with d^2 for d^3 (dimension N/mm,
    not a stress). Textbook (d^3): 26 673 MPa.'
- id: s4.29_FoS_static
  quantity: static factor of safety
  unit: '-'
  value: 2.34
  where: 3.6.5, OCR line 1352
  kind: printed
  depends_on:
  - spring
  note: 'Reproduced only with the source''s errors (d^2; S_s = 793 000 MPa, a x1000 slip). Textbook: 29.73
    with the printed S_s, 0.0297 with S_s = 793 MPa: the spring is overstressed about 34 times.'
- id: s4.30_c_range
  quantity: spring index range of the fatigue check
  unit: '-'
  value:
  - 1.5565
  - 2.9484
  where: 3.6.5, OCR line 1362
  kind: printed
  depends_on:
  - spring
  note: 'Not reproducible: origin unknown; not the index range of the printed diameters (0.937-2.531).'
- id: s4.31_Ks
  quantity: direct-shear factor K_s
  unit: '-'
  value: 1.32
  where: 3.6.5, OCR line 1365
  kind: printed
  depends_on:
  - spring
  note: 1 + 0.5/1.5565 = 1.3212.
- id: s4.32_K
  quantity: Wahl factor K
  unit: '-'
  value: 2.743
  where: 3.6.5, OCR line 1369
  kind: printed
  depends_on:
  - spring
  note: K_W(1.5565) = 2.7428.
- id: s4.33_tau_m
  quantity: mean shear stress
  unit: MPa
  value: 5602.656
  where: 3.6.5, OCR line 1381
  kind: printed
  depends_on:
  - spring
  note: 'Reproduced only with the source''s mixed indices: K_s at c_min = 1.5565 but D at c_max d = 37.4447
    mm. Textbook (one coil, c_max): 4964.2 MPa.'
- id: s4.34_tau_a
  quantity: amplitude shear stress
  unit: MPa
  value: 11379.45
  where: 3.6.5, OCR line 1385
  kind: printed
  depends_on:
  - spring
  note: 'Reproduced only with the source''s error: K_W at c_min with D at c_max, although the printed
    formula shows K_s. Textbook (c_max): 6610.8 MPa.'
- id: s4.35_fs
  quantity: fatigue factor of safety
  unit: '-'
  value: 7.2
  where: 3.6.5, OCR line 1407
  kind: printed
  depends_on:
  - spring
  note: 'Reproduced only with the source''s error: S_se/2 is printed in the fatigue line but S_se is used
    (7.231). Textbook: 3.549 with the source''s stresses; 6.05 with one coil; 0.0061 with the strengths
    in MPa: the spring fails in fatigue.'
- id: s4.36_C_d
  quantity: damping coefficient C_d
  unit: N (s/m)^0.8
  value: 103555.16
  where: 3.8.2, OCR line 1540
  kind: printed
  depends_on:
  - damper
  - spring.P_max_N
  note: 180 300/2^0.8. The printed unit N s/m is wrong for n = 0.8 (N (s/m)^0.8); eq. (3.18) is printed
    with n = 1, which would give 90 150 N s/m.
- id: s4.37_load_383
  quantity: load in the rod check of 3.8.3
  unit: kN
  value: 150.3
  where: 3.8.3, OCR line 1560 ('1.5 x 150.3 KN')
  kind: printed
  depends_on:
  - rod
  - spring.P_max_N
  note: 'Not reproducible: a typo for 180.3 kN (with 150.3 kN, d = 9.745 mm).'
- id: s4.38_A_rod
  quantity: rod area (no unit printed)
  unit: dm^2 (reading)
  value: 0.0077136
  where: 3.8.3, OCR line 1566
  kind: printed
  depends_on:
  - rod
  - spring.P_max_N
  note: 'Not reproducible: no unit; read as 77.136 mm^2 it means d = 9.910 mm, which matches neither load
    (81.69 or 74.59 mm^2), nor d = 9.89 mm (76.82 mm^2), nor d = 10 mm (78.54 mm^2). Computed value shown:
    the Euler-sized rod area in the same reading (dm^2 = 1e4 mm^2), so the deviation compares like with like.'
- id: s4.39_a_p
  quantity: piston deceleration a_p
  unit: m/s^2
  value: 875.24
  where: 3.8.4, OCR line 1633
  kind: printed
  depends_on:
  - damper
  - spring.P_max_N
  - vehicle
  - constants
  note: ''
- id: s4.40_quad
  quantity: quadratic coefficient of the travel equation
  unit: s^-2
  value: 431.621
  where: 3.8.4, OCR line 1643 (eq. 3.27)
  kind: printed
  depends_on:
  - damper
  - spring.P_max_N
  - vehicle
  - constants
  note: a_p/2 = 437.621; the printed 431.621 is probably a digit slip.
- id: s4.41_t
  quantity: piston travel time
  unit: s
  value: 0.015
  where: 3.8.4, OCR line 1645
  kind: printed
  depends_on:
  - damper
  - spring.P_max_N
  - vehicle
  - constants
  note: 'Not reproducible: the positive root is 0.013080 s with the printed coefficient (0.013003 s with
    a_p/2). Physically the damper force decelerates the piston: -a_p/2 t^2 + 2 t - 0.1 = 0 has no real
    root, the piston stops after 2.29 ms and 2.29 mm.'
- id: s4.42_t31_V
  quantity: Table 3.1 velocities
  unit: m/s
  value:
  - 2.0
  - 1.75
  - 1.51
  - 1.28
  - 1.05
  - 0.841
  - 0.636
  - 0.444
  - 0.267
  - 0.112
  where: Table 3.1
  kind: printed
  depends_on:
  - damper
  - spring.P_max_N
  note: 'Generator recovered: V_i = V_max (1 - i/10)^(1/n), n = 0.8. The 1.05 entry is a truncation of
    1.0561 (Table 3.3 prints 1.06).'
- id: s4.43_t31_s
  quantity: Table 3.1 lengths along the piston
  unit: mm
  value:
  - 0.0
  - 0.8
  - 3.203
  - 7.2
  - 12.81
  - 20.01
  - 28.81
  - 39.21
  - 51.22
  - 64.83
  where: Table 3.1
  kind: printed
  depends_on:
  - damper
  - spring.P_max_N
  abs_tol: 1.0e-09
  note: 'Empirical law s_i = 0.8 mm i^2 (generator only partly recovered: no stated origin; the printed
    values are 0.02-0.09 % high). It fits s = a t^2/2 on a uniform time grid, which is incompatible with
    a velocity falling from 2 to 0.11 m/s.'
- id: s4.44_t31_D
  quantity: Table 3.1 valve diameters
  unit: mm
  value:
  - 2.36
  - 2.29
  - 2.2
  - 2.11
  - 2.01
  - 1.9
  - 1.77
  - 1.6
  - 1.43
  - 1.15
  where: Table 3.1
  kind: printed
  depends_on:
  - damper
  - spring.P_max_N
  note: 'Generator D = sqrt(4 sqrt(K_v V)/pi), K_v = A0^2/V0 anchored at the first row (D ~ V^(1/4): the
    n = 1 form of eq. 3.24). K_v is not derivable from the printed inputs. Textbook orifice sizing (rho
    = 870 kg/m^3 assumed, C_q = 1): 1.533 mm at 2 m/s, with a 255 MPa pressure drop.'
- id: s4.45_t33_F
  quantity: Table 3.3 theoretical forces
  unit: N
  value:
  - 180300
  - 162270
  - 144240
  - 126210
  - 108180
  - 90150
  - 72120
  - 54090
  - 36060
  - 18030
  where: Table 3.3, OCR line 1879 ff.
  kind: printed
  depends_on:
  - damper
  - spring.P_max_N
  note: F_i = F_max (1 - i/10) exactly; C_d V^0.8 of the printed velocities agrees within 0.29 %.
- id: s4.45b_t33_V
  quantity: Table 3.3 velocities
  unit: m/s
  value:
  - 2.0
  - 1.75
  - 1.51
  - 1.28
  - 1.06
  - 0.841
  - 0.636
  - 0.444
  - 0.2675
  - 0.1125
  where: Table 3.3
  kind: printed
  depends_on:
  - damper
  - spring.P_max_N
  note: V_i = V_max (1 - i/10)^(1/n).
- id: s4.46_F_cfd
  quantity: CFD force from the probe pressures
  unit: N
  value: 28648.96
  where: 3.8.7, OCR line 1860
  kind: printed
  depends_on:
  - cfd.p_before_Pa
  - cfd.p_after_Pa
  - damper.piston_radius_m
  note: '(p1 - p2) pi (0.015 m)^2; the printed expression has ''15^2'' (mm^2 times Pa, a unit slip) and
    labels both pressures p1. With the rod on one side: 28 874 N or 25 240 N.'
- id: s4.47_C_f
  quantity: coefficient of fluid discharge C_f
  unit: '-'
  value: 0.764
  where: 3.8.7, OCR line 1900
  kind: printed
  depends_on:
  - cfd
  - damper
  - spring.P_max_N
  note: 'Log-log least squares over the five CFD points: A = 79 139.6 N, b = 0.7772 (exponent freed),
    C_f = A/C_d = 0.764227. With b fixed at 0.8: 0.8498.'
- id: s4.48_C_d_req
  quantity: required damping coefficient
  unit: N (s/m)^0.8
  value: 135502.33
  where: 3.8.7, OCR line 1910
  kind: printed
  depends_on:
  - cfd
  - damper
  - spring.P_max_N
  note: C_d/C_f with the unrounded C_f (135 503.13); with C_f = 0.764 it would be 135 543.4.
- id: s4.49_t_cfd
  quantity: CFD simulated time
  unit: s
  value: 0.0015
  where: 3.8.7, OCR lines 1729 and 1835
  kind: printed
  depends_on: []
  note: 'Not reproducible: the settings printed later give 100 x 1.5e-7 s = 1.5e-5 s, 100 times shorter.'
- id: claim.worst_case
  quantity: speed of case 1, introduced by 'Worst case scenario is'
  unit: km/h
  value: 45.0
  where: 3.6.1, OCR line 1175
  kind: input
  depends_on:
  - sudden_bump.speed_m_s
  note: "'Worst case scenario is' introduces case 1's inputs (45 km/h, 127 mm, 6 ms); it compares nothing.
    The chain then continues with case 2 (the gradual bump)."
- id: claim.spring_static_safe
  quantity: '''Hence spring is safe'' (static)'
  unit: '-'
  value: .nan
  where: 3.6.5, OCR line 1354
  kind: statement
  depends_on:
  - spring
  note: 'Reverses once corrected: FoS 0.0297 (textbook, d^3 and S_s in MPa) and 0.94 in the corrected
    chain (d = 12.7 mm, C = 6, 7.08 kN).'
- id: claim.fatigue_safe
  quantity: '''Hence the design is safe'' (fatigue)'
  unit: '-'
  value: .nan
  where: 3.6.5, OCR line 1409
  kind: statement
  depends_on:
  - spring
  note: 'Reverses once corrected: f_s = 0.0061 (textbook) and 0.13 in the corrected chain (S_se/2 line,
    strengths in MPa).'
- id: claim.rod_10mm
  quantity: '''d_rod = 9.89 ~ 10 mm'' adopted'
  unit: '-'
  value: .nan
  where: 3.6.4, OCR line 1291
  kind: statement
  depends_on:
  - rod
  - spring.P_max_N
  note: 10 mm is below the computed Euler minimum of 10.2 mm (buckling FoS 1.39 < 1.5), and at slenderness
    40 Euler does not govern (stress at P_c 3311 MPa). The 10 mm rod is adequate only under the corrected
    load (FoS 35 in buckling).
- id: claim.laminar
  quantity: the real valve flow turns turbulent (source 3.8 conclusion 'changes from laminar to turbulent'; 1 = turbulent)
  unit: '-'
  value: 1.0
  where: 3.8, OCR lines 1519, 1583, 1704
  kind: statement
  depends_on:
  - damper
  - spring.P_max_N
  - assumed_not_from_source.oil_viscosity_m2_s
  note: 'The valves are sized for laminar flow (lines 1519, 1583), and the source itself says the real flow
    changes from laminar to turbulent (line 1704). Computed: 1 if the smallest orifice Reynolds number of the
    textbook valve table over the assumed viscosities exceeds 2300 (the flow is turbulent somewhere
    in the table, as the source says).'
