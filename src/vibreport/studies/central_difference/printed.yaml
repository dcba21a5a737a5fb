# Every number the source (000_5e973eddb04ba214.txt) prints in the worked Examples 1 and 2
# (section 4.3, pp. 37-50). Ids:
#   ex<k>.<name>            system-level quantities of Example k (dt = 0.04 s / 0.05 s)
#   ex<k>.t<time>.<kind>    quantities of the step that produces x(time), in the source's order:
#       F         F(time)                     load at the new time (the source's convention)
#       minus_Tx  -T x(time - dt)
#       F_minus_Tx F(time) - T x(time - dt)   (printed as a partial sum from step 3 on)
#       Rx        R x(time - 2 dt)            (subtracted)
#       Fhat      F(time) - T x(time - dt) - R x(time - 2 dt)
#       x         x(time) = P^-1 Fhat
# source_error: the components the source got wrong by a slip, each with the slip named.
# Computed values come from the source convention in double precision (the full chain).
# The "replay" of a step (its own arithmetic from the printed predecessors and the printed,
# rounded P^-1) is added to the note by the study code.
# ------------------------------------------------------------------ Example 1, dt = 0.04 s
- id: ex1.constants
  quantity: "integration constants a, b, c, d (a0 = 1/dt^2, a1 = 1/(2 dt), a2 = 2 a0, a3 = 1/a2), Example 1"
  unit: "1/s^2, 1/s, 1/s^2, s^2"
  value: [625, 12.5, 1250, 0.0008]
  where: "p. 37, L1489-1515"
  depends_on: []
  note: ""
- id: ex1.aM_diag
  quantity: "a M, Example 1, diagonal"
  unit: kg/s^2
  value: [32150, 62500]
  where: "p. 38, L1516-1530"
  depends_on: [system.M]
  note: "P and R use the correct 31250 (the slip is printed twice, L1524 for P and L1607 for R)."
  source_error:
    "[0]": "a M[0,0] = 625 x 50 = 31250 is printed 32150 (a digit transposition)."
- id: ex1.aM_offdiag
  kind: structural
  quantity: "a M, Example 1, off-diagonal entries (zero because M is diagonal)"
  unit: kg/s^2
  value: [0, 0]
  where: "p. 38, L1516-1530"
  depends_on: [system.M]
  abs_tol: 1.0e-12
  note: "a structural zero of a diagonal mass matrix, trivially reproduced"
- id: ex1.bC
  quantity: "b C, Example 1"
  unit: N/m
  value: [[8750, -35000], [-35000, 153750]]
  where: "p. 38"
  depends_on: [system.C]
  note: ""
- id: ex1.P
  quantity: "effective mass matrix P = a M + b C, Example 1"
  unit: N/m
  value: [[40000, -35000], [-35000, 216250]]
  where: "p. 38"
  depends_on: [system.M, system.C]
  note: ""
- id: ex1.cM_diag
  quantity: "c M, Example 1, diagonal"
  unit: kg/s^2
  value: [62500, 12500]
  where: "p. 38, L1568-1590"
  depends_on: [system.M]
  note: "T uses the correct 125000, so nothing downstream is affected."
  source_error:
    "[1]": "c M[1,1] = 1250 x 100 = 125000 is printed 12500 (a dropped zero)."
- id: ex1.cM_offdiag
  kind: structural
  quantity: "c M, Example 1, off-diagonal entries (zero because M is diagonal)"
  unit: kg/s^2
  value: [0, 0]
  where: "p. 38, L1568-1590"
  depends_on: [system.M]
  note: "a structural zero of a diagonal mass matrix, trivially reproduced"
- id: ex1.T
  quantity: "stiffness matrix T = K - c M, Example 1"
  unit: N/m
  value: [[-59500, -1200], [-1200, -74000]]
  where: "p. 38, L1596"
  depends_on: [system.M, system.K]
  note: "signs lost in the OCR; the step-2 arithmetic (59500 x 7.432e-3 + 1200 x 1.646e-3 = 444.1792) confirms them."
- id: ex1.R
  quantity: "damping matrix R = a M - b C, Example 1"
  unit: N/m
  value: [[22500, 35000], [35000, -91250]]
  where: "p. 38, L1604-1615"
  depends_on: [system.M, system.C]
  note: "the text on p. 35 prints R = ma + cb (a sign typo); the example uses a M - b C. The -91250 sign is lost in the OCR but used in the arithmetic."
- id: ex1.x_start
  kind: structural
  quantity: "starting value x(-dt) = x0 - dt v0 + d a0, Example 1"
  unit: m
  value: [0, 0]
  where: "p. 38, L1627"
  depends_on: [system, load, initial_conditions]
  note: "zero from rest with F(0) = 0: a structural zero, trivially reproduced"
- id: ex1.acc0
  kind: structural
  quantity: "initial acceleration a0 = M^-1 (F(0) - C v0 - K x0), Example 1"
  unit: m/s^2
  value: [0, 0]
  where: "p. 37"
  depends_on: [system, load, initial_conditions]
  note: "zero from rest with F(0) = 0: a structural zero, trivially reproduced"
- id: ex1.detP_terms
  quantity: "terms P11 P22 and P12 P21 of det P, Example 1"
  unit: N^2/m^2
  value: [8.65e9, 1.225e9]
  where: "p. 39, L1654"
  depends_on: [system.M, system.C]
  note: ""
- id: ex1.detP
  quantity: "det P, Example 1"
  unit: N^2/m^2
  value: 7.425e9
  where: "p. 39, L1682"
  depends_on: [system.M, system.C]
  note: ""
- id: ex1.adjP
  quantity: "adj P, Example 1"
  unit: N/m
  value: [[216250, 35000], [35000, 40000]]
  where: "p. 39"
  depends_on: [system.M, system.C]
  note: ""
- id: ex1.Pinv
  quantity: "P^-1, Example 1"
  unit: m/N
  value: [[29.12e-6, 4.71e-6], [4.71e-6, 5.39e-6]]
  where: "p. 39, L1724"
  depends_on: [system.M, system.C]
  note: "printed rounded to 4 figures."
- id: ex1.t0.04.F
  quantity: "F(0.04), step to t = 0.04 s, Example 1"
  unit: N
  value: [239.713, 95.885]
  where: "p. 40, L1755"
  depends_on: [load]
  note: "the load at the NEW time t = 0.04 s gives x(0.04): the source's load-time convention."
- id: ex1.t0.04.x
  quantity: "x(0.04), Example 1"
  unit: m
  value: [7.432e-3, 1.646e-3]
  where: "p. 40, L1759-1764"
  depends_on: [system, load, initial_conditions]
  note: ""
- id: ex1.t0.08.F
  quantity: "F(0.08), step to t = 0.08 s, Example 1"
  unit: N
  value: [420.735, 168.294]
  where: "p. 40"
  depends_on: [load]
  note: ""
- id: ex1.t0.08.minus_Tx
  quantity: "-T x(0.04), step to t = 0.08 s, Example 1"
  unit: N
  value: [444.1792, 130.7224]
  where: "p. 40"
  depends_on: [system, load, initial_conditions]
  note: ""
- id: ex1.t0.08.Fhat
  quantity: "effective force F(0.08) - T x(0.04) - R x(0), Example 1"
  unit: N
  value: [864.9142, 299.0164]
  where: "p. 40, L1900"
  depends_on: [system, load, initial_conditions]
  note: ""
- id: ex1.t0.08.x
  quantity: "x(0.08), Example 1"
  unit: m
  value: [0.02680, 0.00569]
  where: "p. 41, L1936"
  depends_on: [system, load, initial_conditions]
  note: "the slip is carried into t = 0.12 and 0.16 s."
  source_error:
    "[0]": "x1(0.08) is printed 0.02680 for 0.02660 (a one-digit slip); the source's own product line (29.12 x 864.9142 + 4.71 x 299.0164) x 1e-6 gives 0.026595."
- id: ex1.t0.12.F
  quantity: "F(0.12), step to t = 0.12 s, Example 1"
  unit: N
  value: [498.7475, 199.4990]
  where: "p. 41"
  depends_on: [load]
  note: ""
- id: ex1.t0.12.minus_Tx
  quantity: "-T x(0.08), step to t = 0.12 s, Example 1"
  unit: N
  value: [1601.428, 453.22]
  where: "p. 41"
  depends_on: [system, load, initial_conditions]
  note: "Every component that carries a named slip is a source_error, whatever its deviation (the rule of this study)."
  source_error:
    "[0]": "carries the slip in x1(0.08) (0.02680 printed for 0.02660); this step's own arithmetic is right."
    "[1]": "x2 carries the slip in x1(0.08) (0.02680 printed for 0.02660) through the coupling; this step's own arithmetic is right."
- id: ex1.t0.12.F_minus_Tx
  quantity: "partial sum F(0.12) - T x(0.08), Example 1"
  unit: N
  value: [2100.1755, 652.719]
  where: "p. 41, L2050-2071"
  depends_on: [system, load, initial_conditions]
  note: "Every component that carries a named slip is a source_error, whatever its deviation (the rule of this study)."
  source_error:
    "[0]": "carries the slip in x1(0.08) (0.02680 printed for 0.02660); this step's own arithmetic is right."
    "[1]": "x2 carries the slip in x1(0.08) (0.02680 printed for 0.02660) through the coupling; this step's own arithmetic is right."
- id: ex1.t0.12.Rx
  quantity: "R x(0.04) (subtracted), step to t = 0.12 s, Example 1"
  unit: N
  value: [224.83, 109.9225]
  where: "p. 41"
  depends_on: [system, load, initial_conditions]
  note: ""
- id: ex1.t0.12.Fhat
  quantity: "effective force F(0.12) - T x(0.08) - R x(0.04), Example 1"
  unit: N
  value: [1875.3455, 542.7965]
  where: "p. 41, L1949"
  depends_on: [system, load, initial_conditions]
  note: "Every component that carries a named slip is a source_error, whatever its deviation (the rule of this study)."
  source_error:
    "[0]": "carries the slip in x1(0.08) (0.02680 printed for 0.02660); this step's own arithmetic is right."
    "[1]": "x2 carries the slip in x1(0.08) (0.02680 printed for 0.02660) through the coupling; this step's own arithmetic is right."
- id: ex1.t0.12.x
  quantity: "x(0.12), Example 1"
  unit: m
  value: [0.05717, 0.01176]
  where: "p. 41, L2086"
  depends_on: [system, load, initial_conditions]
  note: "Every component that carries a named slip is a source_error, whatever its deviation (the rule of this study)."
  source_error:
    "[0]": "carries the slip in x1(0.08) (0.02680 printed for 0.02660); this step's own arithmetic is right."
    "[1]": "x2 carries the slip in x1(0.08) (0.02680 printed for 0.02660) through the coupling; this step's own arithmetic is right."
- id: ex1.t0.16.F
  quantity: "F(0.16), step to t = 0.16 s, Example 1"
  unit: N
  value: [454.6487, 181.8595]
  where: "p. 42"
  depends_on: [load]
  note: ""
- id: ex1.t0.16.minus_Tx
  quantity: "-T x(0.12), step to t = 0.16 s, Example 1"
  unit: N
  value: [3403.0262, 938.844]
  where: "p. 42, L2193"
  depends_on: [system, load, initial_conditions]
  note: "Every component that carries a named slip is a source_error, whatever its deviation (the rule of this study). The printed x1 component is within 0.22 % of the correct one by accident: the slip lowers it toward the value without the earlier x1(0.08) slip."
  source_error:
    "[0]": "1200 x 0.01176 entered as 1.4112 instead of 14.112 (59500 x 0.05717 + 1.4112 = 3403.026; the step's own arithmetic gives 3415.727)."
    "[1]": "x2 = 1200 x 0.05717 + 74000 x 0.01176 = 938.844 is this step's own arithmetic (replay exact), but it carries the slip in x1(0.08) through x(0.12)."
- id: ex1.t0.16.F_minus_Tx
  quantity: "partial sum F(0.16) - T x(0.12), Example 1"
  unit: N
  value: [3857.6755, 1120.7035]
  where: "p. 42"
  depends_on: [system, load, initial_conditions]
  note: "Every component that carries a named slip is a source_error, whatever its deviation (the rule of this study)."
  source_error:
    "[0]": "carries the slip 1200 x 0.01176 entered as 1.4112 instead of 14.112 in -T x(0.12) (59500 x 0.05717 + 1.4112 = 3403.026; the step's own arithmetic gives 3415.727); within 0.5 % of the correct value by accident."
    "[1]": "x2 carries the slip in x1(0.08) through x(0.12); this component's own arithmetic is right."
- id: ex1.t0.16.Rx
  quantity: "R x(0.08) (subtracted), step to t = 0.16 s, Example 1"
  unit: N
  value: [802.15, 418.7875]
  where: "p. 42"
  depends_on: [system, load, initial_conditions]
  note: "Every component that carries a named slip is a source_error, whatever its deviation (the rule of this study)."
  source_error:
    "[0]": "carries the slip in x1(0.08) (0.02680 printed for 0.02660); this step's own arithmetic is right."
    "[1]": "x2 = R[1,0] x1(0.08) + R[1,1] x2(0.08) carries the slip in x1(0.08) (0.02680 printed for 0.02660); this step's own arithmetic is right."
- id: ex1.t0.16.Fhat
  quantity: "effective force F(0.16) - T x(0.12) - R x(0.08), Example 1"
  unit: N
  value: [3055.5255, 701.916]
  where: "p. 42"
  depends_on: [system, load, initial_conditions]
  note: "Every component that carries a named slip is a source_error, whatever its deviation (the rule of this study)."
  source_error:
    "[0]": "carries both the x1(0.08) slip and the 1.4112-for-14.112 slip of -T x(0.12), which compensate to within 0.5 % of the correct value."
    "[1]": "x2 carries the slip in x1(0.08) through x(0.08) and x(0.12); this component's own arithmetic is right."
- id: ex1.t0.16.x
  quantity: "x(0.16), Example 1"
  unit: m
  value: [0.09213, 0.01817]
  where: "p. 42, L2239"
  depends_on: [system, load, initial_conditions]
  note: "Every component that carries a named slip is a source_error, whatever its deviation (the rule of this study). The printed x1 is within 0.1 % of the correct value only because the errors cancel."
# ------------------------------------------------------------------ Example 2, dt = 0.05 s
  source_error:
    "[0]": "the x1 product line uses 3050.64 instead of the printed F-hat 3055.5255 (29.12 x 3050.64 + 4.71 x 701.916 = 92140.7e-6)."
    "[1]": "x2 = 4.71 x 3055.5255 + 5.39 x 701.916 (e-6) is this step's own arithmetic, but it carries the x1(0.08) and 1.4112 slips through F-hat."
- id: ex2.constants
  quantity: "integration constants a, b, c, d, Example 2"
  unit: "1/s^2, 1/s, 1/s^2, s^2"
  value: [400, 10, 800, 0.00125]
  where: "p. 46, L2440-2462"
  depends_on: []
  note: ""
- id: ex2.aM_diag
  quantity: "a M, Example 2, diagonal"
  unit: kg/s^2
  value: [20000, 40000]
  where: "p. 47"
  depends_on: [system.M]
  note: ""
- id: ex2.aM_offdiag
  kind: structural
  quantity: "a M, Example 2, off-diagonal entries (zero because M is diagonal)"
  unit: kg/s^2
  value: [0, 0]
  where: "p. 47"
  depends_on: [system.M]
  note: "a structural zero of a diagonal mass matrix, trivially reproduced"
- id: ex2.bC
  quantity: "b C, Example 2"
  unit: N/m
  value: [[7000, -28000], [-28000, 123000]]
  where: "p. 47"
  depends_on: [system.C]
  note: ""
- id: ex2.P
  quantity: "effective mass matrix P = a M + b C, Example 2"
  unit: N/m
  value: [[27000, -28000], [-28000, 163000]]
  where: "p. 47, L2465"
  depends_on: [system.M, system.C]
  note: ""
- id: ex2.cM_diag
  quantity: "c M, Example 2, diagonal"
  unit: kg/s^2
  value: [40000, 80000]
  where: "p. 47"
  depends_on: [system.M]
  note: ""
- id: ex2.cM_offdiag
  kind: structural
  quantity: "c M, Example 2, off-diagonal entries (zero because M is diagonal)"
  unit: kg/s^2
  value: [0, 0]
  where: "p. 47"
  depends_on: [system.M]
  note: "a structural zero of a diagonal mass matrix, trivially reproduced"
- id: ex2.T
  quantity: "stiffness matrix T = K - c M, Example 2"
  unit: N/m
  value: [[-37000, -1200], [-1200, -29000]]
  where: "p. 47, L2515"
  depends_on: [system.M, system.K]
  note: ""
- id: ex2.R
  quantity: "damping matrix R = a M - b C, Example 2"
  unit: N/m
  value: [[13000, 28000], [28000, -83000]]
  where: "p. 47, L2551"
  depends_on: [system.M, system.C]
  note: ""
- id: ex2.x_start
  kind: structural
  quantity: "starting value x(-dt), Example 2"
  unit: m
  value: [0, 0]
  where: "p. 47, L2574"
  depends_on: [system, load, initial_conditions]
  note: "zero from rest with F(0) = 0: a structural zero, trivially reproduced"
- id: ex2.acc0
  kind: structural
  quantity: "initial acceleration a0, Example 2"
  unit: m/s^2
  value: [0, 0]
  where: "p. 46"
  depends_on: [system, load, initial_conditions]
  note: "zero from rest with F(0) = 0: a structural zero, trivially reproduced"
- id: ex2.detP_terms
  quantity: "terms P11 P22 and P12 P21 of det P, Example 2"
  unit: N^2/m^2
  value: [4.401e9, 7.84e8]
  where: "p. 48, L2629"
  depends_on: [system.M, system.C]
  note: ""
- id: ex2.detP
  quantity: "det P, Example 2"
  unit: N^2/m^2
  value: 3.617e9
  where: "p. 48, L2631"
  depends_on: [system.M, system.C]
  note: ""
- id: ex2.adjP
  quantity: "adj P, Example 2"
  unit: N/m
  value: [[163000, 28000], [28000, 27000]]
  where: "p. 48"
  depends_on: [system.M, system.C]
  note: ""
- id: ex2.Pinv
  quantity: "P^-1, Example 2"
  unit: m/N
  value: [[45.06e-6, 7.74e-6], [7.74e-6, 7.46e-6]]
  where: "p. 48, L2673"
  depends_on: [system.M, system.C]
  note: "printed rounded to 4 figures."
- id: ex2.t0.05.F
  quantity: "F(0.05), step to t = 0.05 s, Example 2"
  unit: N
  value: [292.5486, 117.0195]
  where: "p. 49"
  depends_on: [load]
  note: "the load at the NEW time t = 0.05 s gives x(0.05): the source's load-time convention."
- id: ex2.t0.05.x
  quantity: "x(0.05), Example 2"
  unit: m
  value: [0.01409, 0.00314]
  where: "p. 49, L2708"
  depends_on: [system, load, initial_conditions]
  note: ""
- id: ex2.t0.10.F
  quantity: "F(0.10), step to t = 0.10 s, Example 2"
  unit: N
  value: [474.4923, 189.7969]
  where: "p. 49, L2836"
  depends_on: [load]
  note: ""
- id: ex2.t0.10.minus_Tx
  quantity: "-T x(0.05), step to t = 0.10 s, Example 2"
  unit: N
  value: [525.098, 107.968]
  where: "p. 50"
  depends_on: [system, load, initial_conditions]
  note: ""
- id: ex2.t0.10.Fhat
  quantity: "effective force F(0.10) - T x(0.05) - R x(0), Example 2"
  unit: N
  value: [999.5903, 297.7649]
  where: "p. 50, L2861"
  depends_on: [system, load, initial_conditions]
  note: ""
- id: ex2.t0.10.x
  quantity: "x(0.10), Example 2"
  unit: m
  value: [0.04735, 0.00996]
  where: "p. 50, L2876"
  depends_on: [system, load, initial_conditions]
  note: "the step heading misprints x_0.5 for x_0.05."
- id: ex2.t0.15.F
  quantity: "F(0.15), step to t = 0.15 s, Example 2"
  unit: N
  value: [477.0429, 190.8172]
  where: "p. 50, L2987"
  depends_on: [load]
  note: ""
- id: ex2.t0.15.minus_Tx
  quantity: "-T x(0.10), step to t = 0.15 s, Example 2"
  unit: N
  value: [1763.902, 345.66]
  where: "p. 50"
  depends_on: [system, load, initial_conditions]
  note: ""
- id: ex2.t0.15.F_minus_Tx
  quantity: "partial sum F(0.15) - T x(0.10), Example 2"
  unit: N
  value: [2240.9449, 536.4772]
  where: "p. 50, L2990-3011"
  depends_on: [system, load, initial_conditions]
  note: ""
- id: ex2.t0.15.Rx
  quantity: "R x(0.05) (subtracted), step to t = 0.15 s, Example 2"
  unit: N
  value: [271.09, 133.9]
  where: "p. 50"
  depends_on: [system, load, initial_conditions]
  note: ""
- id: ex2.t0.15.Fhat
  quantity: "effective force F(0.15) - T x(0.10) - R x(0.05), Example 2"
  unit: N
  value: [1969.8549, 402.5772]
  where: "p. 50"
  depends_on: [system, load, initial_conditions]
  note: "printed correctly, but both product lines of x(0.15) then use 402.7965 instead of 402.5772 (L2895, L3049; a copying slip, cf. Example 1's 542.7965); no visible effect at the printed digits of x(0.15)."
- id: ex2.t0.15.x
  quantity: "x(0.15), Example 2"
  unit: m
  value: [0.09188, 0.01825]
  where: "p. 50, L3027"
  depends_on: [system, load, initial_conditions]
  note: "the product lines use 402.7965 for 402.5772; with either value the result rounds to the printed digits."
