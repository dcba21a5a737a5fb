# Every number the source (Green and Kreul 2009) states or implies, with the value the
# source states or that its MATLAB appendix implies. "implied": the code computes it but the
# paper prints no number (OCR lost every displayed equation but eq. 1); the value is the
# spec's double-precision recomputation of the code, so the comparison checks our chain.
# "claim": a statement of the text turned into a number (the note says how).
- id: omega
  kind: code
  quantity: "drive circular frequency w = 60*2*pi"
  unit: rad/s
  value: 376.9911
  where: "code: w=60*2*pi"
  depends_on: [excitation.frequency_Hz]
  note: "implied by the code"
- id: I1
  kind: code
  quantity: "second moment of area of a thick plate, b t1^3/12"
  unit: m^4
  value: 5.766223e-9
  where: "code: I1"
  depends_on: [plates.width_m, plates.types.thick.thickness_m]
  note: "implied by the code"
- id: I2
  kind: code
  quantity: "second moment of area of a thin plate, b t2^3/12"
  unit: m^4
  value: 1.737890e-9
  where: "code: I2"
  depends_on: [plates.width_m, plates.types.thin.thickness_m]
  note: "implied by the code"
- id: k1
  kind: code
  quantity: "tip stiffness of one thick plate, 3 E I1 / l^3"
  unit: N/m
  value: 1.379553e+6
  where: "code: k1"
  depends_on: [plates.youngs_modulus_Pa, plates.length_m, plates.width_m, plates.boundary_condition, plates.types.thick.thickness_m]
  note: "implied by the code"
- id: k2
  kind: code
  quantity: "tip stiffness of one thin plate, 3 E I2 / l^3"
  unit: N/m
  value: 4.157854e+5
  where: "code: k2"
  depends_on: [plates.youngs_modulus_Pa, plates.length_m, plates.width_m, plates.boundary_condition, plates.types.thin.thickness_m]
  note: "implied by the code"
- id: k1_over_k2
  kind: code
  quantity: "stiffness ratio thick/thin plate, (t1/t2)^3"
  unit: "-"
  value: 3.318
  where: "code: k1, k2"
  depends_on: [plates.types.thick.thickness_m, plates.types.thin.thickness_m]
  note: "implied by the code"
- id: meq
  kind: code
  quantity: "'equivalent mass' meq = 0.5 m R^2 (a mass moment of inertia)"
  unit: kg m^2
  value: 1.045159
  where: "eq. (6); code: meq"
  depends_on: [bowl.mass_kg, bowl.radius_m, bowl.inertia_model]
  note: "implied by the code; meq is a moment of inertia in kg m^2, not a mass"
- id: ceq
  kind: code
  quantity: "air-damping coefficient ceq as coded (eq. 2)"
  unit: "N s (as written; used as N m s/rad)"
  value: 2.628292e-7
  where: "eq. (2); code: ceq"
  depends_on: [air_damping.viscosity_Pa_s, air_damping.d_m, air_damping.h_m, air_damping.l1_m]
  note: "implied by the code; reproduced, but the formula's units (Pa s m^2 = N s) are neither torsional nor translational"
- id: redesign.kT
  kind: code
  quantity: "total plate stiffness of the redesign, kt = 5 k1 + k2"
  unit: N/m
  value: 7.313550e+6
  where: "code: kt=5*k1+k2"
  depends_on: &plates_all [plates.youngs_modulus_Pa, plates.length_m, plates.width_m, plates.boundary_condition, plates.types.thick.thickness_m, plates.types.thin.thickness_m, configurations.redesign]
  note: "implied by the code"
- id: redesign.keq
  kind: code
  quantity: "torsional stiffness of the redesign, keq = kt R^2"
  unit: N m/rad
  value: 3.821912e+5
  where: "eq. (9); code: keq"
  depends_on: [plates.youngs_modulus_Pa, plates.length_m, plates.width_m, plates.boundary_condition, plates.types.thick.thickness_m, plates.types.thin.thickness_m, configurations.redesign, bowl.radius_m]
  note: "implied by the code"
- id: redesign.wn
  kind: code
  quantity: "natural circular frequency of the redesign, sqrt(keq/meq)"
  unit: rad/s
  value: 604.7128
  where: "eq. (7); code: wn"
  depends_on: &wn_redesign [plates.youngs_modulus_Pa, plates.length_m, plates.width_m, plates.boundary_condition, plates.types.thick.thickness_m, plates.types.thin.thickness_m, configurations.redesign, bowl.radius_m, bowl.mass_kg, bowl.inertia_model]
  note: "implied by the code"
- id: redesign.fn
  kind: code
  quantity: "natural frequency of the redesign"
  unit: Hz
  value: 96.243
  where: "code: wn/(2 pi)"
  depends_on: *wn_redesign
  note: "implied by the code"
- id: redesign.cc
  kind: code
  quantity: "critical damping of the redesign, 2 meq wn"
  unit: N m s/rad
  value: 1264.04
  where: "eq. (10); code: cc"
  depends_on: *wn_redesign
  note: "implied by the code"
- id: redesign.beta
  kind: code
  quantity: "frequency ratio of the redesign, w/wn (code r)"
  unit: "-"
  value: 0.623422
  where: "eq. (11); code: r"
  depends_on: &beta_redesign [plates.youngs_modulus_Pa, plates.length_m, plates.width_m, plates.boundary_condition, plates.types.thick.thickness_m, plates.types.thin.thickness_m, configurations.redesign, bowl.radius_m, bowl.mass_kg, bowl.inertia_model, excitation.frequency_Hz]
  note: "implied by the code"
- id: redesign.zeta
  kind: code
  quantity: "air-damping ratio of the redesign, ceq/cc (text: 'relatively close to zero')"
  unit: "-"
  value: 2.0793e-10
  where: "eq. (12); code: z; text p. 69"
  depends_on: [plates.youngs_modulus_Pa, plates.length_m, plates.width_m, plates.boundary_condition, plates.types.thick.thickness_m, plates.types.thin.thickness_m, configurations.redesign, bowl.radius_m, bowl.mass_kg, bowl.inertia_model, air_damping]
  note: "implied by the code; the qualitative claim 'relatively close to zero' holds"
- id: redesign.theta
  quantity: "steady amplitude of the redesign (Fig. 4; text: 'exactly what we desired', .09)"
  unit: rad
  value: 0.09
  where: "text p. 72; Fig. 4; code: Theta"
  depends_on: &theta_redesign [plates.youngs_modulus_Pa, plates.length_m, plates.width_m, plates.boundary_condition, plates.types.thick.thickness_m, plates.types.thin.thickness_m, configurations.redesign, bowl.radius_m, bowl.mass_kg, bowl.inertia_model, excitation.frequency_Hz, excitation.amplitude, excitation.amplitude_kind]
  note: "the code gives 0.0856 rad, 4.9 % below the stated 0.09, a gap hard to see on the plot the authors read it from"
- id: redesign.velocity_amplitude
  kind: code
  quantity: "angular velocity amplitude of the redesign, Theta w (code thetadot)"
  unit: rad/s
  value: 32.270
  where: "code: thetadot"
  depends_on: *theta_redesign
  note: "implied by the code once its defects are fixed: thetadot(i) = Theta*w*cos(w*t(i)), not theta*w*sin(w*t(i))"
- id: original.kT
  kind: reconstructed
  quantity: "total plate stiffness of the original set 8+1 (inferred)"
  unit: N/m
  value: 1.145221e+7
  where: "inferred: the redesign plus the three removed thick plates"
  depends_on: [plates.youngs_modulus_Pa, plates.length_m, plates.width_m, plates.boundary_condition, plates.types.thick.thickness_m, plates.types.thin.thickness_m, configurations.original]
  note: "not printed: the value under the original set inferred as the redesign plus the three removed thick plates (8+1)"
- id: original.fn
  kind: reconstructed
  quantity: "natural frequency of the original set 8+1 (inferred)"
  unit: Hz
  value: 120.434
  where: "inferred: the redesign plus the three removed thick plates"
  depends_on: &wn_original [plates.youngs_modulus_Pa, plates.length_m, plates.width_m, plates.boundary_condition, plates.types.thick.thickness_m, plates.types.thin.thickness_m, configurations.original, bowl.radius_m, bowl.mass_kg, bowl.inertia_model]
  note: "not printed: the value under the inferred original set 8+1"
- id: original.beta
  kind: reconstructed
  quantity: "frequency ratio of the original set 8+1 (inferred)"
  unit: "-"
  value: 0.498197
  where: "inferred: the redesign plus the three removed thick plates"
  depends_on: [plates.youngs_modulus_Pa, plates.length_m, plates.width_m, plates.boundary_condition, plates.types.thick.thickness_m, plates.types.thin.thickness_m, configurations.original, bowl.radius_m, bowl.mass_kg, bowl.inertia_model, excitation.frequency_Hz]
  note: "not printed: the value under the inferred original set 8+1"
- id: original.theta
  kind: reconstructed
  quantity: "steady amplitude of the original set (Fig. 3; text: 'currently [lost] rad')"
  unit: rad
  value: .nan
  where: "text p. 71; Fig. 3"
  depends_on: [plates.youngs_modulus_Pa, plates.length_m, plates.width_m, plates.boundary_condition, plates.types.thick.thickness_m, plates.types.thin.thickness_m, configurations.original, bowl.radius_m, bowl.mass_kg, bowl.inertia_model, excitation.frequency_Hz, excitation.amplitude, excitation.amplitude_kind]
  note: "not printed legibly: the number is lost in the OCR ('our total displacement is currently rad'), so there is no source value; ours is the reconstruction under the inferred original set 8+1"
- id: one_removed.theta
  kind: reconstructed
  quantity: "steady amplitude with one thick plate removed, 7+1 (first trial)"
  unit: rad
  value: 0.0529330
  where: "text p. 71 (no number printed)"
  depends_on: [plates.youngs_modulus_Pa, plates.length_m, plates.width_m, plates.boundary_condition, plates.types.thick.thickness_m, plates.types.thin.thickness_m, configurations.one_removed, bowl.radius_m, bowl.mass_kg, bowl.inertia_model, excitation.frequency_Hz, excitation.amplitude, excitation.amplitude_kind]
  note: "not printed: the value under the inferred original set 8+1 minus one thick plate (the text's first trial)"
- id: one_removed.fn
  kind: reconstructed
  quantity: "natural frequency with one thick plate removed, 7+1"
  unit: Hz
  value: 112.948
  where: "text p. 71 (no number printed)"
  depends_on: [plates.youngs_modulus_Pa, plates.length_m, plates.width_m, plates.boundary_condition, plates.types.thick.thickness_m, plates.types.thin.thickness_m, configurations.one_removed, bowl.radius_m, bowl.mass_kg, bowl.inertia_model]
  note: "not printed: the value under the inferred original set 8+1 minus one thick plate (the text's first trial)"
- id: claim.one_third.stiffness
  printed_as: "1/3"
  quantity: "'only 1/3 of the total desired change', read as the share of the stiffness change to 0.09 rad given by one thick plate"
  unit: "-"
  value: 0.3333333333333333
  where: "text p. 71"
  depends_on: &chain_all [plates.youngs_modulus_Pa, plates.length_m, plates.width_m, plates.boundary_condition, plates.types.thick.thickness_m, plates.types.thin.thickness_m, configurations.original, configurations.one_removed, bowl.radius_m, bowl.mass_kg, bowl.inertia_model, excitation.frequency_Hz, excitation.amplitude, excitation.amplitude_kind, constraint.theta_max_rad]
  note: "stiffness reading: one thick plate supplies k1/dk_needed = 0.317 of the stiffness change that gives 0.09 rad exactly; this is 5.02 % below 1/3, just outside the 5 % band of 'close'. It fits the text's own logic '1/3 per plate, therefore three plates' (three plates give 95.0 % of the change)."
- id: claim.one_third.displacement
  printed_as: "1/3"
  quantity: "'only 1/3 of the total desired change in maximum displacement', read as the share of the change in Theta to 0.09 rad"
  unit: "-"
  value: 0.3333333333333333
  where: "text p. 71"
  depends_on: *chain_all
  note: "displacement reading: 0.186 under the inferred 8+1 original. Because 1/Theta is linear in the plate count, the first plate's share of any three-plate change is below 1/3 for every parameter set, so this reading cannot hold together with 'three plates give exactly 0.09' (a 7+1 original would fit this reading, 0.337, but contradicts the code and 'three')."
- id: claim.three_plates
  quantity: "'removed three large plates' to reach 0.09 rad: thick plates removed from the original in the best set within the limit"
  unit: plates
  value: 3
  where: "text pp. 71-72"
  note: "the search's best set within the limit is the original minus three thick plates (the code's 5+1)."
- id: claim.damping_no_change
  kind: statement
  quantity: "'no considerable change in total displacement' from damping: relative amplitude change 1 - Theta_d/Theta of the redesign"
  unit: "-"
  value: 0.0
  where: "text p. 69"
  depends_on: [plates.youngs_modulus_Pa, plates.length_m, plates.width_m, plates.boundary_condition, plates.types.thick.thickness_m, plates.types.thin.thickness_m, configurations.redesign, bowl.radius_m, bowl.mass_kg, bowl.inertia_model, excitation.frequency_Hz, air_damping]
  note: "claim of no change taken as 0; computed analytically as (2 zeta beta)^2/(2 (1-beta^2)^2) = 9.0e-20, far below machine epsilon; the phase lag is 4.2e-10 rad"
- id: claim.transient_ignored
  kind: statement
  quantity: "'the particular solution dominates' (homogeneous solution ignored): transient decay time 1/(zeta wn) of the redesign with the source's air damping"
  unit: s
  value: .nan
  where: "text p. 69"
  depends_on: [bowl.radius_m, bowl.mass_kg, bowl.inertia_model, air_damping]
  note: "a claim without a number: with the source's own damping the transient decays with 1/(zeta wn) = 7.95e6 s (92 days), so the homogeneous part never dies out in operation; true only with structural damping (about 0.08 s at zeta = 0.02)"
- id: claim.no_spring_damage
  kind: statement
  quantity: "'without causing damage to the spring': thick-plate bending stress of the redesign / assumed yield strength (claim implies <= 1)"
  unit: "-"
  value: 1.0
  where: "text p. 72"
  depends_on: [plates.youngs_modulus_Pa, plates.length_m, plates.width_m, plates.boundary_condition, plates.types.thick.thickness_m, plates.types.thin.thickness_m, configurations.redesign, bowl.radius_m, bowl.mass_kg, bowl.inertia_model, excitation.frequency_Hz, excitation.amplitude, excitation.amplitude_kind, assumed_not_from_source.yield_strength_Pa]
  note: "not supported: the source has no stress model; sigma = 3 E t1 R Theta / (2 l^2) = 3104 MPa, about 12 times an assumed 250 MPa yield (mild steel, not from the source)"
- id: theta_max
  kind: input
  quantity: "allowed angular amplitude (electromagnet-bowl gap)"
  unit: rad
  value: 0.09
  where: "text p. 71"
  depends_on: [constraint.theta_max_rad]
  note: "an input echoed back (the study's constraint.theta_max_rad), not a reproduction. Stated; physically doubtful: the rim travel R theta_max = 20.6 mm is about 20 times a typical magnet gap, and the code's unused x = 0.001 m would give 0.00437 rad"
- id: fig.t_end
  kind: code
  quantity: "end of the time window of Figs. 3/4"
  unit: s
  value: 0.05
  where: "code: t(i)=(i-1)/10000, i = 1:501"
  depends_on: [time_response]
  note: "implied by the code"
- id: fig.n_points
  kind: code
  quantity: "samples of Figs. 3/4"
  unit: "-"
  value: 501
  where: "code: for i = 1:501"
  depends_on: [time_response]
  note: "implied by the code"
- id: fig.periods
  kind: code
  quantity: "drive periods shown in Figs. 3/4"
  unit: "-"
  value: 3.0
  where: "code: time grid and w"
  depends_on: [time_response, excitation.frequency_Hz]
  note: "implied by the code"
