# Column mapping of the SPHERIC Test 2 experiment (Kleefsman et al. 2005) for `shipwave compare series`.
#
# Gauges are identified by POSITION (scene frame, metres), never by column label: in this file the
# labels H1 and H3 are swapped with respect to the probe positions (see spheric_test2/README.txt).
# A simulated probe series (probes.csv column "<probe>_<quantity>_<unit>", e.g. H3_height_m) is
# matched to the experimental column of the same quantity whose position lies within
# position_tolerance_m of the probe's position.  Probe positions are taken from the run record
# (scene_config.probes of run.json) when the scene declares them, else from simulated_probes below.
#
# Keys
#   reference.file          data file, relative to this mapping file
#   reference.format        whitespace | csv | csv_decimal_comma
#   reference.header_lines  lines before the data; the last one holds the column labels
#   reference.time_column   0-based column of the time [s]
#   gauges[].column         0-based column; gauges[].label_in_file is checked against the header
#   gauges[].quantity/unit  must equal the <quantity>_<unit> of the simulated column
#   gauges[].position_m     [x, y, z] of the sensor (z of wave probes: 0, ignored for height)
#   arrival_threshold       per quantity: the first time the series exceeds it is reported as arrival
#   dry_value               per quantity: the value a simulated NaN stands for (a dry wave gauge: 0 m)
name: spheric_test2
reference:
  file: spheric_test2/test_case_2_exp_data.dat
  format: whitespace
  header_lines: 1
  time_column: 0
  citation: "Kleefsman et al. 2005, J. Comput. Phys. 206:363-393; SPHERIC Test 2 data (Issa & Violeau 2006)"
position_tolerance_m: 0.02
# The in-run wave gauges write NaN when no water is found in their column (dry): that is a height of 0.
dry_value: {height: 0.0}
arrival_threshold: {height: 0.02, pressure: 1000.0}
gauges:
  - {column: 1, label_in_file: "P1 (Pa)", quantity: pressure, unit: Pa, position_m: [0.8245, 0.471, 0.021]}
  - {column: 2, label_in_file: "P2 (Pa)", quantity: pressure, unit: Pa, position_m: [0.8245, 0.471, 0.061]}
  - {column: 3, label_in_file: "P3 (Pa)", quantity: pressure, unit: Pa, position_m: [0.8245, 0.471, 0.101]}
  - {column: 4, label_in_file: "P4 (Pa)", quantity: pressure, unit: Pa, position_m: [0.8245, 0.471, 0.141]}
  - {column: 5, label_in_file: "P5 (Pa)", quantity: pressure, unit: Pa, position_m: [0.8035, 0.471, 0.161]}
  - {column: 6, label_in_file: "P6 (Pa)", quantity: pressure, unit: Pa, position_m: [0.7635, 0.471, 0.161]}
  - {column: 7, label_in_file: "P7 (Pa)", quantity: pressure, unit: Pa, position_m: [0.7235, 0.471, 0.161]}
  - {column: 8, label_in_file: "P8 (Pa)", quantity: pressure, unit: Pa, position_m: [0.6835, 0.471, 0.161]}
  # wets first (0.218 s): the probe nearest the gate
  - {column: 9, label_in_file: "H1 (m)", quantity: height, unit: m, position_m: [1.488, 0.5, 0.0]}
  - {column: 10, label_in_file: "H2 (m)", quantity: height, unit: m, position_m: [0.992, 0.5, 0.0]}
  # wets last (0.920 s): in the lee of the box
  - {column: 11, label_in_file: "H3 (m)", quantity: height, unit: m, position_m: [0.496, 0.5, 0.0]}
  # starts at 0.547 m: in the reservoir
  - {column: 12, label_in_file: "H4 (m)", quantity: height, unit: m, position_m: [2.638, 0.5, 0.0]}
# Positions of the simulated probes, by the names of the TNL-SPH convention (H1 = x 0.496 m), used only
# when the run record does not declare its probes.
simulated_probes:
  H1: [0.496, 0.5, 0.0]
  H2: [0.992, 0.5, 0.0]
  H3: [1.488, 0.5, 0.0]
  H4: [2.638, 0.5, 0.0]
  P1: [0.8245, 0.471, 0.021]
  P2: [0.8245, 0.471, 0.061]
  P3: [0.8245, 0.471, 0.101]
  P4: [0.8245, 0.471, 0.141]
  P5: [0.8035, 0.471, 0.161]
  P6: [0.7635, 0.471, 0.161]
  P7: [0.7235, 0.471, 0.161]
  P8: [0.6835, 0.471, 0.161]
