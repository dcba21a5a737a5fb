# Printed values and statements of source 001 (sections 3.5-3.8, chapter 4) for this study.
# kind: printed (a number the source prints) | statement (a claim without a number of its own).
# A statement has value 1 ("the claim holds"); the study's computed value is 1 where our numbers
# support the claim (in the part its status names) and 0 where they refute it.
- id: p.mass
  kind: printed
  quantity: "sprung mass on the rear wheel (56.5 + 50 + 100 kg)"
  unit: kg
  value: 206.0
  where: "3.8.4 ('the mass of the vehicle is 206 kg'), from 3.6"
  depends_on: []
  note: "ours: 56.5 + 50 + 100 = 206.5 kg; the source divides 2060 N by g = 10."
- id: p.Cd
  kind: printed
  quantity: "damper coefficient Cd = 180.3 kN / (2 m/s)^0.8"
  unit: "N s^0.8/m^0.8 (printed N s/m)"
  value: 103555.16
  where: "3.8.2"
  depends_on: []
  note: "the printed unit N s/m is wrong for n = 0.8."
- id: p.k
  kind: printed
  quantity: "spring coefficient from 180.3 kN = k x 5.673^m"
  unit: "N/mm^m (printed N/mm)"
  value: 1000.0
  where: "3.6.3"
  depends_on: [system.spring.design_power]
  note: "close: the source rounds k; read as 1000 N/mm^3 (cubic spring)."
- id: p.deflection
  kind: printed
  quantity: "spring deflection at 180.3 kN"
  unit: mm
  value: 5.673
  where: "3.6.3"
  depends_on: [system.spring]
  note: "ours: (180.3 kN / k_3)^(1/3) with k_3 = 1000 N/mm^3."
- id: p.integral_m1
  kind: reconstructed
  quantity: "spring integral w gamma_m at m = 1 ('Integral ... = 1')"
  unit: "-"
  value: 1.0
  where: "3.5.1 (linear check)"
  depends_on: []
- id: p.integral_n1
  kind: printed
  quantity: "damper integral gamma_n at n = 1 ('Integral ... = 1')"
  unit: "-"
  value: 1.0
  where: "3.5.1 (linear check)"
  depends_on: []
- id: p.P_static
  kind: printed
  quantity: "static rear-wheel load (56.5 + 50) x 9.81 + 100 x 9.81 (used as force scale P)"
  unit: N
  value: 2060.0
  where: "3.6"
  depends_on: []
  source_error: "an arithmetic slip: (56.5 + 50) x 9.81 = 1044.8 N is printed as 1060 N (not a rounding), and 1060 + 981 = 2041 N, not 2060 N; 2060 N is 206 kg at g = 10 m/s^2."
  note: "the study uses 2060 N, as the source does, as a harmonic force amplitude (not as a static preload)."
- id: p.P_bump
  kind: printed
  quantity: "gradual-bump force 206 x 289.35 + 2060 (used as force scale P)"
  unit: N
  value: 61665.72
  where: "3.6.1"
  depends_on: []
- id: S1
  kind: statement
  quantity: "EOM M x'' + c x'^n + k x^m = P sin wt"
  unit: "1 = holds"
  value: 1.0
  where: "3.5.1, eq. (3.1)"
  depends_on: []
- id: S2
  kind: structural
  quantity: "harmonic steady state x = X sin(wt - phi)"
  unit: "1 = holds"
  value: 1.0
  where: "3.5.1, eq. (3.2)"
  depends_on: [system, forced_response.illustrative_damper_ref_force, forced_response.root_scan,
               time_domain.points, time_domain.rtol, time_domain.atol,
               time_domain.regularization_rel, time_domain.steady_state_tol,
               time_domain.max_periods, time_domain.samples_per_period]
- id: S3
  kind: statement
  quantity: "c1 = c_n X^(n-1) w^(n-1) gamma_n, gamma_n = (4w/pi) int cos^(n+1)"
  unit: "1 = holds"
  value: 1.0
  where: "3.5.1, eq. (3.12)"
  depends_on: []
- id: S4
  kind: statement
  quantity: "k1 = k_m X^(m-1) w gamma_m"
  unit: "1 = holds"
  value: 1.0
  where: "3.5.1, eq. (3.9)"
  depends_on: []
- id: S5
  kind: structural
  quantity: "the integrals do not depend on phi, so phi is omitted"
  unit: "1 = holds"
  value: 1.0
  where: "3.5.1"
  depends_on: []
- id: S6
  kind: statement
  quantity: "m = n = 1 gives k1 = k_m, c1 = c_n and the linear equation"
  unit: "1 = holds"
  value: 1.0
  where: "3.5.1"
  depends_on: []
- id: S7
  kind: statement
  quantity: "phase tan(phi)"
  unit: "1 = holds"
  value: 1.0
  where: "3.5.2, eq. (3.14)"
  depends_on: []
- id: S8
  kind: statement
  quantity: "force amplitude P^2"
  unit: "1 = holds"
  value: 1.0
  where: "3.5.2, eq. (3.15)"
  depends_on: []
- id: S9
  kind: statement
  quantity: "force transmissibility"
  unit: "1 = holds"
  value: 1.0
  where: "3.5.2, eq. (3.16)"
  depends_on: [system, forced_response.illustrative_damper_ref_force, forced_response.root_scan,
               time_domain.points, time_domain.rtol, time_domain.atol,
               time_domain.regularization_rel, time_domain.steady_state_tol,
               time_domain.max_periods, time_domain.samples_per_period]
- id: S10
  kind: statement
  quantity: "w_n = sqrt(k_m X^(m-1) w gamma_m / M)"
  unit: "1 = holds"
  value: 1.0
  where: "3.5.3, eq. (3.17)"
  depends_on: []
- id: S11
  kind: statement
  quantity: "at m = 1 the natural frequency is constant"
  unit: "1 = holds"
  value: 1.0
  where: "3.7.1"
  depends_on: [system]
- id: S12
  kind: statement
  quantity: "at m = 3 the system becomes stable and the resonance region is obtained (n = 1)"
  unit: "fraction of the tested conditions in which it holds"
  value: 1.0
  where: "3.7.2"
  depends_on: [system, sweeps]
- id: S13
  kind: statement
  quantity: "m can be increased but there is a manufacturing constraint"
  unit: "1 = holds"
  value: 1.0
  where: "3.7.2"
  depends_on: []
- id: S14
  kind: statement
  quantity: "at n = 0.2 the transmissibility ratio is decreasing (m = 1); choose n as small as possible"
  unit: "fraction of the tested conditions in which it holds"
  value: 1.0
  where: "3.7.3, 3.8.4"
  depends_on: [system, sweeps]
- id: S15
  kind: statement
  quantity: "when the amplitude is low the transmissibility ratio is high and vice versa; amplitude inversely proportional to TR"
  unit: "fraction of the tested conditions in which it holds"
  value: 1.0
  where: "3.7.4, ch. 4"
  depends_on: [system, sweeps]
- id: S16
  kind: statement
  quantity: "the nonlinear curve has its resonance region left of the linear one"
  unit: "fraction of the tested conditions in which it holds"
  value: 1.0
  where: "3.7.5"
  depends_on: [system, sweeps]
- id: S17
  kind: statement
  quantity: "the unavoidable resonance is shifted to low speeds and with less amplitude"
  unit: "fraction of the tested conditions in which it holds"
  value: 1.0
  where: "3.7.5"
  depends_on: [system, sweeps]
- id: S18
  kind: statement
  quantity: "TR at resonance is less than for the linear curve"
  unit: "fraction of the tested conditions in which it holds"
  value: 1.0
  where: "3.7.5"
  depends_on: [system, sweeps]
- id: S19
  kind: statement
  quantity: "Fig. 3.14, comparison at beginning"
  unit: "1 = holds"
  value: 1.0
  where: "3.7.5"
  depends_on: [system, sweeps]
- id: S20
  kind: statement
  quantity: "the nonlinear suspension gives better results than the linear"
  unit: "1 = holds"
  value: 1.0
  where: "ch. 4"
  depends_on: [system, forced_response.cases, forced_response.root_scan]
- id: S21
  kind: statement
  quantity: "good results when the damper power is below one and the spring power is larger"
  unit: "fraction of the tested conditions in which it holds"
  value: 1.0
  where: "ch. 4"
  depends_on: [system, sweeps]
- id: S22
  kind: statement
  quantity: "a compromise is needed: the parameters contradict each other and manufacturability"
  unit: "1 = holds"
  value: 1.0
  where: "ch. 4"
  depends_on: []
- id: S23
  kind: statement
  quantity: "Fourier functions can be used to solve such non-linear equations"
  unit: "1 = holds"
  value: 1.0
  where: "abstract"
  depends_on: []
- id: S24
  kind: statement
  quantity: "converting the non-linear solution into linear confirms the correctness"
  unit: "1 = holds"
  value: 1.0
  where: "abstract"
  depends_on: [system, forced_response.illustrative_damper_ref_force, forced_response.root_scan,
               time_domain.points, time_domain.rtol, time_domain.atol,
               time_domain.regularization_rel, time_domain.steady_state_tol,
               time_domain.max_periods, time_domain.samples_per_period]
- id: S25
  kind: statement
  quantity: "parameters: mass 206 kg, Cd = 103555.16 with n = 0.8, k = 1000 N/mm"
  unit: "1 = holds"
  value: 1.0
  where: "3.6, 3.8"
  depends_on: []
