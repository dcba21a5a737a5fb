# Every number and claim of the source (student portfolio, ENEM2001, source 003) that the
# spec's section 4 audits. kind: printed (a number the source prints), statement (a claim
# without a number of its own), code (implied by the source's MATLAB, not printed),
# reconstructed (lost in the OCR, reconstructed by us). Inputs the source prints are
# compared with the value used ("input, used as printed").
- id: q1.road_amplitude
  kind: input
  quantity: "road sine amplitude Y0"
  unit: m
  value: 0.01
  where: "Q1 iii: y(t) = (0.01 m) sin(w_b t)"
  depends_on: [road.sine.amplitude]
  note: "input, used as printed"
- id: q1.rate_constant
  kind: circular
  quantity: "w_b per km/h, 2 pi 1000/(3600 lambda) with lambda = 6 m (inferred)"
  unit: rad/s per km/h
  value: 0.2909
  digits: 4
  printed_as: "0.2909"
  where: "Q1 iii: w_b = ... = 0.2909 v rad/s"
  depends_on: [road.sine.wavelength]
  note: "circular: lambda = 6 m is back-solved from this number (5.9998 m), so agreeing with it checks nothing. The printed unit chain '[1/3600][hour/3600 s][2 pi/cycle]' is garbled: it lacks 1000 m/km and 1/lambda."
- id: q1.omega_b_0
  kind: structural
  quantity: "w_b at 0 km/h"
  unit: rad/s
  value: 0.0
  where: "Q1 iii: w_b(0 kph) = 0 rad/s"
  depends_on: [road.sine.wavelength]
- id: q1.omega_b_50
  kind: circular
  quantity: "w_b at 50 km/h"
  unit: rad/s
  value: 14.545
  where: "Q1 iii: w_b(50 kph) = 14.545 rad/s"
  depends_on: [road.sine.wavelength, road.sine.speed_limit_km_h]
  note: "circular: it follows from the printed 0.2909 x 50 = 14.545 with the back-solved lambda (14.5444 with lambda = 6 m exactly)"
- id: q1.speed_limit
  kind: input
  quantity: "town speed limit"
  unit: km/h
  value: 50.0
  where: "Q1 iii"
  depends_on: [road.sine.speed_limit_km_h]
  note: "input, used as printed"
- id: q1.mass
  kind: input
  quantity: "body mass m ('25 tonnes')"
  unit: kg
  value: 25000.0
  where: "Q1 MATLAB: m=25e3; % 25 tonnes"
  depends_on: [m1_sdof.cases.source]
  note: "input, used as printed and flagged: a Jeep Grand Cherokee has a curb mass of about 2.0-2.4 t (a quarter car about 500 kg); 25 t with the printed k gives a 0.16 Hz body frequency, far below the usual 1-1.5 Hz. The plausible quarter-car case is run beside it."
- id: q1.k_c
  kind: input
  quantity: "stiffness k and damping c of the Q1 model"
  unit: "N/m, N s/m"
  value: [25000.0, 16000.0]
  where: "Q1 MATLAB: k=25e3; c=16000"
  depends_on: [m1_sdof.cases.source]
  note: "input, used as printed"
- id: q1.damp
  kind: code
  quantity: "damp(ZbZr): natural frequency and damping ratio (not printed)"
  unit: "rad/s, -"
  value: [1.0, 0.32]
  where: "Q1 MATLAB: [Wn, zeta]=damp(ZbZr)"
  depends_on: [m1_sdof.cases.source]
  note: "the output is not printed; these are the values the code's m, k, c imply"
- id: q1.damped_free_formula
  depends_on: []   # a statement or method constant: no config input changes it
  kind: statement
  quantity: "damped free vibration written as (A + B t) e^(-b t/2m)"
  unit: "-"
  value: .nan
  where: "Q1 ii text"
  note: "(A + B t) e^(-c t/2m) is the critically damped solution (zeta = 1); the underdamped case of the source's model (zeta = 0.32) is e^(-zeta wn t)[u0 cos wd t + (v0 + zeta wn u0)/wd sin wd t], see the free-vibration figure"
- id: q1.fourth_power_law
  depends_on: []   # a statement or method constant: no config input changes it
  kind: statement
  quantity: "'fourth power' law between pavement damage and static axle load"
  unit: "-"
  value: .nan
  where: "Q1 iii text"
  note: "unchecked: a qualitative statement (AASHO road test fourth-power law) with no number to check"
- id: q2.eigen_value
  kind: circular
  quantity: "'eigen-value' det(r_sys) of the Q2 MATLAB fragment"
  unit: "N^2/m^2"
  value: -3.0976e10
  where: "Q2 iii: eig_val=det(r_sys) ... -3.0976e10"
  depends_on: [m2b_quarter_car.k1]
  note: "circular: k_tire = 176 kN/m is back-solved from this number, so the agreement checks only the diagnosis. It is a determinant, not an eigenvalue: with the uncoupled frequencies w_car^2 = k_sys/m_car and w_tire^2 = k_tire/m_tire, r1 = k_tire and r2 = 0, so det = -k_tire^2. At the true natural frequencies (7.63 and 59.4 rad/s) det(K - w^2 M) = 0; the code's topology (tyre spring between body and wheel) is inverted."
- id: q2.eigenvector
  depends_on: []   # a statement or method constant: no config input changes it
  kind: statement
  quantity: "'eigenvector' = inverse(r_sys) * [0; 0]"
  unit: "-"
  value: .nan
  where: "Q2 iii: eig_vec=r_sys1*b_out"
  note: "always [0; 0]; mode shapes come from the null space of K - w^2 M: A1/A2 = 0.1687 (bounce) and -49.41 (wheel hop), see modes.csv"
- id: q2.mode_count
  depends_on: []   # a statement or method constant: no config input changes it
  kind: statement
  quantity: "'there are 3N-5 modes'"
  unit: "-"
  value: .nan
  where: "Q2 iv text"
  note: "3N-5 counts the vibration modes of a linear molecule; a lumped model with n DOF has n modes (2 for Q2)"
- id: q2.forced_inputs
  kind: input
  quantity: "forced example k ('50k'), m, w"
  unit: "N/m, kg, rad/s"
  value: [50000.0, 1000.0, 125.6]
  where: "Q2 v: 50 k 1000 (125.6)^2"
  depends_on: [m2c_forced_example.k, m2c_forced_example.m, m2c_forced_example.omega]
  note: "input, used as printed (reading of '50k' as 50 000 N/m inferred); w = 125.6 rad/s is about 2 pi 20 Hz, r = 17.76"
- id: q2.x
  kind: printed
  quantity: "forced example amplitude x = f0/|k - m w^2|"
  unit: m
  value: 1.58e-9
  where: "Q2 v: x=1.58e-9 m"
  depends_on: [m2c_forced_example]
  note: "the exponent is wrong: f0/|k - m w^2| = 2500/1.5725e7 = 1.5898e-4 m with the inferred f0 = 2.5 kN (the mantissa 1.58 is this value truncated). With the receptance 6.359e-8 m/N, 1.58e-9 m would need a force of only 0.0248 N, which nothing in the source suggests, and the undamped identity f_T = k x fails by a factor 1e5 (50 000 x 1.58e-9 = 7.9e-5 N, not 7.946 N)."
- id: q2.f_T
  kind: circular
  quantity: "forced example transmitted force f_T"
  unit: N
  value: 7.946
  where: "Q2 v: f_T = 7.946 N"
  depends_on: [m2c_forced_example]
  note: "circular: f0 = 2 500 N is not printed and is back-solved from this line. The numerator '5000^2' is read as k^2 = 50 000^2 (a digit dropped); f_T = f0 k/|k - m w^2| = 7.949 N."
- id: q2.sweep
  kind: input
  quantity: "source sweep 'from 0.5 to 0.75 in steps of 0.05' (first, last)"
  unit: "Hz (assumed)"
  value: [0.5, 0.75]
  where: "Q2 v text"
  depends_on: [m2b_quarter_car.source_sweep]
  note: "input, used as printed; the swept quantity and its unit are not stated (read as the input frequency in Hz)"
- id: q3.table
  kind: input
  quantity: "Q3 parameter table: k1, m1, k2 (3 cases), c1 '1.4', m3, k3 '15'"
  unit: "kN/m, kg, kN/m x3, kN s/m (inferred), kg, kN/m (inferred)"
  value: [135.0, 49.8, 5.7, 11.5, 2.85, 1.4, 90.0, 15.0]
  where: "Q3 table"
  depends_on: [m3_seat]
  note: "input, used as printed; the units of '1.4' and '15' are missing (read as kN s/m and kN/m); the sprung mass, suspension and seat damping are missing (assumed 466.5 kg, 290 and 500 N s/m)"
- id: q3.eigen_value
  kind: printed
  quantity: "'eigen-value' of the Q3 MATLAB fragment"
  unit: "N^2/m^2"
  value: -6.789e6
  where: "Q3 iii: eigen-value is given as -6.789e6"
  depends_on: [m3_seat]
  note: "not reproducible, so no value is shown against it: the Q2 2x2 pattern reused for a 3-DOF model gives -k1^2 = -1.8225e10 (tyre pair) or -k3^2 = -2.25e8 (seat pair), neither of them a reading of the printed number; -6.789e6 would need a coupling stiffness of 2 605.6 N/m, which matches no listed value. The 3-DOF natural frequencies are in modes.csv."
- id: q3.typo_m1
  depends_on: []   # a statement or method constant: no config input changes it
  kind: statement
  quantity: "sprung-mass equation begins with 'm1 g1''"
  unit: "-"
  value: .nan
  where: "Q3 ii equations"
  note: "should be m2 g2'' (the sprung mass); off-diagonal signs lost in the OCR; the eigenproblem must be 3x3"
- id: q4.plant_coefficients
  kind: printed
  quantity: "plant 1/(s^2 + 10 s + 50): c/m and k/m"
  unit: "1/s, 1/s^2"
  value: [10.0, 50.0]
  where: "Q4 iv and code: sys=1/(s^2+(c/m)s+(k/m))"
  depends_on: [m4_rig.m, m4_rig.k, m4_rig.c]
  note: "the mass-normalised plant (input F/m)"
- id: q4.gains
  kind: input
  quantity: "PID gains kp, ki, kd"
  unit: "(N/kg)/m, (N/kg)/(m s), (N/kg) s/m"
  value: [350.0, 300.0, 50.0]
  where: "Q4 code"
  depends_on: [m4_rig.kp, m4_rig.ki, m4_rig.kd]
  note: "input, used as printed; their units depend on the plant form (mass-normalised in the code)"
- id: q4.time_grid
  kind: input
  quantity: "step time grid t = 0:0.01:2 (step, end)"
  unit: s
  value: [0.01, 2.0]
  where: "Q4 code"
  depends_on: [m4_rig.dt, m4_rig.t_end]
  note: "input, used as printed; the response has not settled at 2 s (y(2 s) = 0.975, 2 % settling at 2.27 s)"
- id: q4.max_force
  kind: printed
  quantity: "'maximum force from the hydraulic ram' 1/(0^2 + 10*0 + 50)"
  unit: "'kN' (printed)"
  value: 0.02
  where: "Q4 iv: 1/50 = 0.02 kN"
  depends_on: [m4_rig.m, m4_rig.k, m4_rig.c]
  note: "the arithmetic is right but the quantity is not a force: 0.02 s^2 is the mass-normalised static compliance m/k (physical 1/k = 1.818e-4 m/N). Holding a stroke X takes k X = 5.5 kN per metre (55 N for 10 mm); in the step response the peak ram force is the derivative kick, (kp + kd N) m = 588.5 kN per metre with the filter N = 100 rad/s."
- id: q4.zn_rules
  depends_on: []   # a statement or method constant: no config input changes it
  kind: structural
  quantity: "ZN ultimate-cycle rules: P 0.5 Kc; PI 0.45 Kc, Pc/1.2; PID 0.6 Kc, 0.5 Pc, Pc/8"
  unit: "-"
  value: [0.5, 0.45, 1.2, 0.6, 0.5, 8.0]
  where: "Q4 iii table"
  note: "the standard rules (column 'Tr' should be Ti; Kc and Pc are Ku and Pu)"
- id: q4.zn_used
  depends_on: []   # a statement or method constant: no config input changes it
  kind: statement
  quantity: "the gains were moderated 'using the Nichols-Ziegler tuning method'"
  unit: "-"
  value: .nan
  where: "Q4 iii text"
  note: "the ultimate-cycle method has no finite ultimate gain on a second-order plant: with P control the characteristic polynomial s^2 + (c/m) s + (k/m + K) is Hurwitz for every K > -k/m and the phase of G reaches -180 deg only as w -> infinity (gain margin infinite)."
- id: q5.inputs
  kind: input
  quantity: "roller mechanism m1, m2, k1, k2, c1, c2, J"
  unit: "kg, kg, N/m, N/m, N s/m, N s/m, kg m^2"
  value: [35.0, 15.0, 5500.0, 768.0, 13500.0, 15670.0, 0.1]
  where: "Q5 code"
  depends_on: [m5_roller.m1, m5_roller.m2, m5_roller.k1, m5_roller.k2, m5_roller.c1, m5_roller.c2, m5_roller.J0]
  note: "input, used as printed; c1 and c2 are about 24 x the critical damping (c_cr = 1.23 kN s/m), a possible unit error (not corrected)"
- id: q5.c_damp
  kind: code
  quantity: "'critical damping factor' c_damp = (c1+c2)/sqrt((k1+k2)(mL + J 4/(c1+c2))) (not printed)"
  unit: "-"
  value: 52.10590
  where: "Q5 code: c_damp"
  depends_on: [m5_roller]
  note: "the code's value; the code puts (c1 + c2) where the pulley diameter d^2 belongs and drops the 1/2, so c_damp = 2 zeta of its mass. The correct damping ratio is zeta = b/(2 sqrt(k_e m_eq)) = 23.78 for d = 0.2 m (26.05 with the code's m_eq); the label names neither c_cr nor zeta."
- id: q5.Wn
  kind: code
  quantity: "Wn = sqrt((k1+k2)/(mL + J 4/(c1+c2))) (not printed)"
  unit: rad/s
  value: 11.19643
  where: "Q5 code: Wn"
  depends_on: [m5_roller]
  note: "the code's value (pulley term 1.37e-5 kg instead of 4 J0/d^2); corrected: 10.221 rad/s for d = 0.2 m, 8.345 (d = 0.1), 10.730 (d = 0.3)"
- id: q5.pendulum
  depends_on: []   # a statement or method constant: no config input changes it
  kind: statement
  quantity: "pendulum-type equation theta'' = m2 r L cos(theta) phi''/(J0 + m2 L^2) + ..."
  unit: "-"
  value: .nan
  where: "Q5 ii"
  note: "unchecked: unused and undefined (r, L and phi are never defined and the Q5 code does not use it), so there is nothing to check"
