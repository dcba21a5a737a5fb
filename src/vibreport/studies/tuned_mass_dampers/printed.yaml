# Numbers printed in Vickery, Galsworthy & Gerges (2001), source 002 (spec section 4.1, rows 1-45).
# `value` is the printed number; where the OCR lost it, the value the spec reconstructs (the note
# says so). Qualitative statements are compared as indicators (1 = the statement holds).
# depends_on: config key prefixes of the inputs the value depends on ([] = none).

- id: s2.M_over_building_mass
  quantity: "generalised mass M / building mass (Section 4 building)"
  unit: "-"
  value: 0.30
  where: "Section 2, p. 693: 'typically about 30 %'"
  depends_on: [building_utube.m_kg, building_utube.mu, building_utube.height_m, building_utube.plan_m, building_utube.bulk_density_kg_m3]
  digits: 1
  printed_as: "30%"
  note: "a 'typical' value (one significant digit); M = m/mu = 12.5e6 kg against 43.2e6 kg gives 0.289, which rounds to the printed 0.3."
- id: s2.f_opt_below_one
  kind: statement
  quantity: "optimum tuning ratio 'slightly lower than unity', mu = 0.02 (1 = holds)"
  unit: "-"
  value: 1
  where: "Section 2, p. 694"
  depends_on: [linear_charts.fig2.mu]
  note: ""
- id: s2.zeta2_opt_rule
  kind: statement
  quantity: "optimum zeta2 'close to sqrt(mu)/2', mu = 0.02 (exact H2 optimum, primary normalisation)"
  unit: "-"
  value: 0.0707107
  where: "Section 2, p. 694 (value of the rule; digits lost in the OCR)"
  depends_on: [linear_charts.fig2.mu, constants.zeta2_normalisation]
  note: "approximate rule ('close to'): the exact H2 optimum is 0.06915 in the primary normalisation (0.07019 own-normalised, -0.7 %)."
- id: s3.rule_f
  kind: statement
  quantity: "rule f = 1/(1+mu) against the exact optimum f, mu = 0.02"
  unit: "-"
  value: 0.980392
  where: "Section 3, relation (i)"
  depends_on: [linear_charts.fig2.mu]
  note: "computed value is the exact H2 optimum sqrt(1+mu/2)/(1+mu)."
- id: s3.rule_zeta_e
  kind: statement
  quantity: "rule zeta_e = sqrt(mu)/4, mu = 0.02 (exact zeta_e at the rule point)"
  unit: "-"
  value: 0.0353553
  where: "Section 3, relation (i)"
  depends_on: [linear_charts.fig2.mu, constants.zeta2_normalisation]
  note: "exact optimum 0.035442 (+0.25 %)."
- id: s3.rule_R
  kind: statement
  quantity: "rule R = 1/sqrt(2 mu), mu = 0.02 (exact R at the rule point)"
  unit: "-"
  value: 5.0
  where: "Section 3, relation (i)"
  depends_on: [linear_charts.fig2.mu, constants.zeta2_normalisation]
  note: "at the exact optimum R = 5.062 (+1.2 %)."
- id: s3.relation_ii
  kind: reconstructed
  quantity: "relation (ii) zeta2 -> 0: zeta_e/zeta2 -> 1 + mu at f = 1/(1+mu), mu = 0.02 (zeta2 = 1e-4)"
  unit: "-"
  value: 1.02
  where: "Section 3, relation (ii)"
  depends_on: [linear_charts.fig2.mu]
  note: "OCR keeps only 'e 2, R 1/'; value reconstructed from the closed form (R -> sqrt((1+mu)/mu) = 7.141)."
- id: s3.relation_iii
  kind: reconstructed
  quantity: "relation (iii) zeta2 -> inf: zeta_e -> mu/(4 (1+mu) zeta2) at zeta2 = 10, mu = 0.02"
  unit: "-"
  value: 4.90196e-4
  where: "Section 3, relation (iii)"
  depends_on: [linear_charts.fig2.mu]
  note: "OCR keeps nothing; value reconstructed from the closed form (R -> 1/(2 sqrt(1+mu) zeta2))."
- id: s3.cycle_energy_v2
  kind: statement
  quantity: "E(a) = (8/3) c w^2 a^3 of a V^2 damper (normalised: c = w = a = 1), by quadrature over a cycle"
  unit: "-"
  value: 2.6666667
  where: "Section 3, p. 694"
  depends_on: []
  note: "formula; the linear and friction forms are checked in checks.csv."
- id: s3.mean_energy_v2
  kind: statement
  quantity: "E_bar = 4 sqrt(2 pi) c w^2 sigma^3 of a V^2 damper (normalised: c = w = sigma = 1), Rayleigh quadrature"
  unit: "-"
  value: 10.026513
  where: "Section 3, p. 695"
  depends_on: []
  note: "formula; the linear and friction forms are checked in checks.csv."
- id: s3.mu
  kind: reconstructed
  quantity: "mass ratio mu of the Section 3 example (from the printed f = 1/(1+mu) = 0.99)"
  unit: "-"
  value: 0.01
  where: "Section 3, p. 696 (value lost in the OCR)"
  depends_on: [example_v2_250t.mu]
  note: "value lost; inferred. 1/0.99 - 1 = 0.0101 (the printed f has two digits); mu = 0.01 also gives zeta2 = sqrt(mu)/2 = 0.05 and M = 25e6 kg."
- id: s3.f
  kind: circular
  quantity: "tuning f = 1/(1+mu), Section 3"
  unit: "-"
  value: 0.99
  where: "Section 3, p. 696"
  depends_on: [example_v2_250t.mu]
  note: "circular: mu = 0.01 is lost in the OCR and inferred from this printed f (s3.mu), so 1/(1+mu) returns it by construction; not a reproduction."
- id: s3.R
  kind: reconstructed
  quantity: "R at the Section 3 design (f = 0.99, zeta2 = 0.05)"
  unit: "-"
  value: 7.07
  where: "Section 3, p. 696 (values lost in the OCR: zeta2 = 0.05, zeta_e = 0.025, R = 7.07)"
  depends_on: [example_v2_250t.mu, example_v2_250t.f, example_v2_250t.zeta2_design, constants]
  note: "values lost in the OCR, reconstructed 1/sqrt(2 mu); zeta_e = 0.024999 at the same point."
- id: s3.a_hat
  kind: reconstructed
  quantity: "a_hat = 13/sqrt(1 + zeta_e/zeta1), Section 3"
  unit: "milli-g"
  value: 6.95
  where: "Section 3, p. 696 (value lost in the OCR)"
  depends_on: [example_v2_250t, constants]
  note: "value lost in the OCR; reconstructed."
- id: s3.min_reduction
  kind: statement
  quantity: "'reduce the acceleration by at least 35 %' at 13 milli-g: simulated V^2 TMD, sample-max basis (1 = holds)"
  unit: "-"
  value: 1
  where: "Section 3, p. 696"
  depends_on: [example_v2_250t, constants, simulation.record_s, simulation.warmup_s, simulation.dt_per_period, simulation.n_samples, simulation.seed, simulation.force_band_over_OmegaO, simulation.calibration, simulation.run_both_calibrations, simulation.cases.fig4]
  note: ""
- id: s3.x_hat
  quantity: "peak primary displacement x_hat = a_hat g_n/Omega_O^2, Section 3"
  unit: "m"
  value: 0.069
  where: "Section 3, p. 696"
  depends_on: [example_v2_250t, constants]
  note: "0.0674 m with zeta_e = 0.025 (zeta1 = 0, the source's method); 0.0697 m with the exact zeta_e = 0.0227 including zeta1: the printed value lies between the two variants."
- id: s3.xr_hat
  quantity: "peak relative motion R x_hat, Section 3"
  unit: "m"
  value: 0.503
  where: "Section 3, p. 696"
  depends_on: [example_v2_250t, constants]
  note: "with x_hat = 0.069 the printed value implies R = 7.29; no variant gives that (7.07 primary normalisation, 7.11 own normalisation or exact optimum, 6.74 with zeta1). Downstream values use the printed 0.503 where the source does."
- id: s3.sigma_r
  kind: reconstructed
  quantity: "rms relative motion 0.503/3.6, Section 3"
  unit: "m"
  value: 0.14
  where: "Section 3, p. 696 (value lost in the OCR)"
  depends_on: [constants.peak_factor]
  note: "arithmetic on the printed 0.503 m; the recomputed chain gives 0.1325 m (inherits s3.xr_hat)."
- id: s3.peak_factor
  quantity: "peak factor 3.6 of a 30 min Gaussian record (Davenport, nu = f_O = 0.16 Hz)"
  unit: "-"
  value: 3.6
  where: "Section 3, p. 696"
  depends_on: [example_v2_250t.fO_Hz, simulation.record_s, constants.peak_factor]
  note: "Davenport's expected peak factor is 3.54 at 0.16 Hz and 3.60 at 0.20 Hz (Section 4 building); the simulated 30-min mean maxima are lower (3.1-3.3 without TMD)."
- id: s3.C
  quantity: "V^2 coefficient C = zeta2 m/(sqrt(2/pi) sigma_r f), Section 3, with the printed sigma_r = 0.503/3.6"
  unit: "N/(m/s)^2"
  value: 110000
  where: "Section 3, p. 696"
  depends_on: [example_v2_250t, constants]
  digits: 2
  printed_as: "110,000"
  note: "two significant figures; the inverted ratio omega_O/Omega_O gives 111 000 (+0.9 %), no ratio 112 100 (+1.9 %), the recomputed chain sigma_r 119 400 (+8.6 %). Section 4 fixes the ratio to f. The simulated optimum is flat around 110-130 k (optimisation scan)."
- id: s3.aref_1000yr
  kind: input
  quantity: "reference acceleration of the 1000-year return period, Fig. 4 building"
  unit: "milli-g"
  value: 45.0
  where: "Section 3, p. 697 (also 13 mg ~ 10 yr; Section 4: 20 and 70 mg)"
  depends_on: [example_v2_250t.aref_1000yr_mg]
  note: "a source input (wind climate), not checkable; compared with the value used."
- id: s4.margin
  quantity: "target 12 milli-g over design 10 milli-g ('20 % error')"
  unit: "-"
  value: 1.2
  where: "Section 4, p. 697"
  depends_on: [building_utube.a_max_mg, building_utube.a_design_target_mg]
  note: ""
- id: s4.zeta_e
  kind: reconstructed
  quantity: "zeta_e = sqrt(mu)/4, Section 4 (exact zeta_e at f = 0.98, zeta2 = sqrt(mu)/2)"
  unit: "-"
  value: 0.0354
  where: "Section 4, p. 697 (value lost in the OCR)"
  depends_on: [building_utube.mu, building_utube.f, constants]
  note: "value lost in the OCR; reconstructed."
- id: s4.response_ratio
  quantity: "response ratio a_hat/a_ref = sqrt(zeta1/(zeta1 + zeta_e)), Section 4 (the source's 'reduction factor'; the reduction is 1 minus it)"
  unit: "-"
  value: 0.47
  where: "Section 4, p. 697"
  depends_on: [building_utube.mu, building_utube.f, building_utube.zeta1, constants]
  note: "0.482 with the exact zeta_e including zeta1."
- id: s4.a_hat
  quantity: "peak acceleration with the TMD, Section 4"
  unit: "milli-g"
  value: 9.4
  where: "Section 4, p. 697"
  depends_on: [building_utube.mu, building_utube.f, building_utube.zeta1, building_utube.aref_10yr_mg, constants]
  note: "9.64 with the exact zeta_e including zeta1; simulated V^2 in tables/monte_carlo.csv (all below 12 milli-g)."
- id: s4.m
  quantity: "water mass m = rho_w B D L"
  unit: "kg"
  value: 250000
  where: "Section 4, p. 699"
  depends_on: [building_utube.utube.rho_w, building_utube.utube.B_m, building_utube.utube.D_m, building_utube.utube.L_m]
  note: ""
- id: s4.f
  quantity: "omega_O/Omega_O = 1/(1+mu), Section 4"
  unit: "-"
  value: 0.98
  where: "Section 4, p. 699"
  depends_on: [building_utube.mu]
  note: ""
- id: s4.R
  quantity: "R at f = 0.98, zeta2 = sqrt(mu)/2, Section 4"
  unit: "-"
  value: 5.0
  where: "Section 4, p. 699"
  depends_on: [building_utube.mu, building_utube.f, constants]
  note: ""
- id: s4.sigma_R
  kind: reconstructed
  quantity: "sigma_R = R sigma_1 at the design point (a_hat = 9.4 milli-g)"
  unit: "m"
  value: 0.0811
  where: "Section 4, p. 699 (values lost in the OCR)"
  depends_on: [building_utube.mu, building_utube.f, building_utube.zeta1, building_utube.aref_10yr_mg, building_utube.fO_Hz, constants]
  note: "value lost in the OCR; reconstructed (sigma_1 = 0.01622 m)."
- id: s4.C
  quantity: "V^2 coefficient C of the U-tube damper"
  unit: "N/(m/s)^2"
  value: 279000
  where: "Section 4, p. 699"
  depends_on: [building_utube.mu, building_utube.m_kg, building_utube.f, building_utube.zeta1, building_utube.aref_10yr_mg, building_utube.fO_Hz, constants]
  note: ""
- id: s4.C_L
  quantity: "loss coefficient C_L = 2 c/(rho_w A_o (L/L_e)^2) for L/L_e = 0.95"
  unit: "-"
  value: 62
  where: "Section 4, p. 699"
  depends_on: [building_utube, constants]
  note: "L/L_e = 0.95 is inferred (lost in the OCR) from this value and the reservoir rise."
- id: s4.tmd_frequency
  quantity: "TMD frequency f_O 0.20/1.02"
  unit: "Hz"
  value: 0.196
  where: "Section 4, p. 699"
  depends_on: [building_utube.fO_Hz, building_utube.f]
  note: ""
- id: s4.perforated_plate_C_L
  quantity: "C_L of a plate with 48 mm holes at 100 mm centres, (1/(C_c beta) - 1)^2 (consistency with C_L = 62)"
  unit: "-"
  value: 62
  where: "Section 4, p. 699"
  depends_on: [building_utube.utube.hole_d_m, building_utube.utube.hole_pitch_m, building_utube.utube.contraction_coeff]
  note: "consistency check with a textbook correlation (porosity 0.181, C_c = 0.62); Idelchik's thin-plate correlation gives about 66 (+7 %)."
- id: s4.air_share
  quantity: "air-spring share of the U-tube stiffness"
  unit: "-"
  value: 0.87
  where: "Section 4, p. 699"
  depends_on: [building_utube.utube]
  note: "K_a is not printed: 121.6 kPa (1.2 p_atm) is inferred from this value and p_max; the adiabatic 141.9 kPa gives 0.889 (+2.2 %)."
- id: s4.tuned_frequency
  quantity: "frequency of the chosen U-tube geometry (A_R = 30 m^2, L/L_e = 0.95, H = 0.9 m)"
  unit: "Hz"
  value: 0.196
  where: "Section 4, p. 699"
  depends_on: [building_utube.utube, building_utube.m_kg]
  note: "internal inconsistency: the printed geometry gives k = 490 kN/m and 0.223 Hz (0.238 Hz with the adiabatic K_a). Tuning to 0.196 Hz needs gamma + K_a/(2H) = 59.9 kN/m^3, i.e. H = 1.21 m (K_a = 121.6 kPa) or 1.42 m (141.9 kPa), or L/L_e = 0.74; one of H, K_a, A_R, L_e must differ from the printed set."
- id: s4.a_2sigma
  quantity: "typical water amplitude a = 2 sigma_R"
  unit: "m"
  value: 0.16
  where: "Section 4, p. 699"
  depends_on: [building_utube.mu, building_utube.f, building_utube.zeta1, building_utube.aref_10yr_mg, building_utube.fO_Hz, constants]
  digits: 2
  printed_as: "0.16m"
  note: "ours 0.162 m."
- id: s4.a_over_d
  quantity: "a/d of the orifice plate"
  unit: "-"
  value: 6.7
  where: "Section 4, p. 699"
  depends_on: [building_utube, constants]
  note: "a/d = 0.162/0.048 = 3.4 (3.33 with the printed a = 0.16 m); the printed 6.7 equals 2a/d (stroke over diameter) or a/(d/2)."
- id: s4.sigma_R_1000yr
  quantity: "sigma_R at the 1000-year level, linearised V^2 TMD (a_ref = 70 milli-g)"
  unit: "m"
  value: 0.18
  where: "Section 4, p. 699"
  depends_on: [building_utube, simulation.cases.fig6, constants]
  digits: 2
  printed_as: "0.18m"
  note: "zeta2_eq = 0.159, zeta_e = 0.0259."
- id: s4.xr_hat_1000yr
  quantity: "peak relative motion x_hat_r at the 1000-year level"
  unit: "m"
  value: 0.648
  where: "Section 4, p. 699"
  depends_on: [building_utube, simulation.cases.fig6, constants]
  note: "the printed value is 3.6 x the rounded 0.18 of s4.sigma_R_1000yr; ours is 3.6 x the unrounded 0.182 = 0.655 m. The +1.1 % is that rounding alone, the same deviation as s4.sigma_R_1000yr, which is reproduced because 0.182 rounds to its two printed digits; 0.648 is printed to three digits, so the same rule makes this row close."
- id: s4.rise
  quantity: "maximum rise in the reservoir (L/L_e)(A_o/A_R) x_hat_r"
  unit: "m"
  value: 0.205
  where: "Section 4, p. 699"
  depends_on: [building_utube, simulation.cases.fig6, constants]
  note: "0.95 x 0.648/3 = 0.2052 m from the printed x_hat_r; the unrounded chain gives 0.207 m."
- id: s4.v_max
  quantity: "maximum flow velocity in the tube (L/L_e) g_p Omega_O sigma_R"
  unit: "m/s"
  value: 0.78
  where: "Section 4, p. 699"
  depends_on: [building_utube, simulation.cases.fig6, constants]
  note: ""
- id: s4.p_max
  quantity: "design pressure of the sealed reservoir K_a rise/H"
  unit: "kPa"
  value: 27.5
  where: "Section 4, p. 700"
  depends_on: [building_utube, simulation.cases.fig6, constants]
  note: "K_a is not printed; the printed value implies K_a = 120.7 kPa at H = 0.9 m with the printed rise (27.7 kPa with 121.6 kPa and rise 0.205 m; 32.3 kPa with the adiabatic 141.9 kPa)."
- id: s4.orifice_dp
  kind: reconstructed
  quantity: "pressure drop across the orifice plate C_L rho_w V^2/2"
  unit: "kPa"
  value: 18.9
  where: "Section 4, p. 700 (value lost in the OCR)"
  depends_on: [building_utube, simulation.cases.fig6, constants]
  note: "value lost in the OCR; reconstructed."
- id: s4.free_space
  kind: statement
  quantity: "water motion 'very small compared to the free space of about 1.0 m' (1 = rise and tube stroke below it)"
  unit: "-"
  value: 1
  where: "Section 4, p. 699"
  depends_on: [building_utube, simulation.cases.fig6, constants]
  note: ""
- id: s4.Fr_opt
  quantity: "optimum friction force F_r = sqrt(2 pi) zeta2 k sigma_R/f"
  unit: "N"
  value: 5560
  where: "Section 4, p. 700"
  depends_on: [building_utube.mu, building_utube.m_kg, building_utube.f, building_utube.zeta1, building_utube.aref_10yr_mg, building_utube.fO_Hz, constants]
  note: ""
