# Values of the seed paper (Marrone, Bouscasse & Colagrossi, "Simulating ship wave patterns through a
# 3D parallel SPH code"), transcribed from the paper's tables.
# Decimal commas of the paper written as points; N_part in millions.
table_I:
  title: "TABLE I. PRELIMINARY COMPUTATIONS (breaking wave on a ruled-surface channel wall, H = 1 m, Fn_H = 2)"
  columns: [H_pj, N_part_1e6, H_pj_over_dx, dx]
  units: {H_pj: m, N_part_1e6: "10^6", H_pj_over_dx: "1", dx: m}
  rows:
    Break1: {H_pj: 0.5, N_part_1e6: 4, H_pj_over_dx: 12.5, dx: 0.04}
    Break2: {H_pj: 0.5, N_part_1e6: 32, H_pj_over_dx: 25, dx: 0.02}
table_III:
  title: "TABLE III. WAVE AND BOW PATTERN COMPUTATIONS (Alliance hull, Fn = 0.328)"
  columns: [X_min, X_max, Y_max, Z_min, N_part_1e6, D_over_dx, t_f_sqrt_g_over_L, dx_over_L, multires_ratio]
  units: {X_min: L, X_max: L, Y_max: L, Z_min: L, N_part_1e6: "10^6", D_over_dx: "1", t_f_sqrt_g_over_L: "1",
          dx_over_L: "1", multires_ratio: "1"}
  rows:
    Test4: {X_min: -0.26, X_max: 1, Y_max: 0.8, Z_min: -0.26, N_part_1e6: 17, D_over_dx: 25.2, t_f_sqrt_g_over_L: 5, dx_over_L: 0.0025, multires_ratio: 1}
    Test5: {X_min: -0.26, X_max: 2, Y_max: 0.8, Z_min: -0.56, N_part_1e6: 65, D_over_dx: 25.2, t_f_sqrt_g_over_L: 10, dx_over_L: 0.0025, multires_ratio: 1}
    Test6: {X_min: -0.26, X_max: 1, Y_max: 0.8, Z_min: -0.26, N_part_1e6: 22, D_over_dx: 38, t_f_sqrt_g_over_L: 4, dx_over_L: 0.0017, multires_ratio: 1.5}
    Test7: {X_min: -0.26, X_max: 1, Y_max: 0.8, Z_min: -0.26, N_part_1e6: 145, D_over_dx: 75.9, t_f_sqrt_g_over_L: 4, dx_over_L: 0.0008, multires_ratio: 1.5}
