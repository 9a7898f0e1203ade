# Cases of tests/tools/test_cli.cpp; see tests/tools/README.md for the keys.
- name: post_effective_table
  files: {t.yaml: "report: effective-table\nreference: paper-table2\n"}
  run: sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml -o mf.h5 -q && {bin}/sfrc-post t.yaml mf.h5 -o report --json
  json: [models.mori-tanaka.E11, files, text]
  values: {models.mori-tanaka.E11: [9.233e9, 0.5e6]}  # the paper's Table 2
  creates: ["{tmp}/report/table.csv", "{tmp}/report/table.md"]

- name: post_unknown_report
  run: sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml -o mf.h5 -q && {bin}/sfrc-post mf.h5 -o report --set report=tabel
  exit: 1
  stderr: [report, tabel, effective-table]
  absent: ["{tmp}/report"]

- name: post_convergence_without_members
  run: sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml -o mf.h5 -q && {bin}/sfrc-post mf.h5 -o report --set report=convergence --set x=voxels
  exit: 1
  stderr: [members, sfrc-run]
  absent: ["{tmp}/report"]

- name: post_wrong_kind
  run: sfrc-fibres -o f.h5 -q && {bin}/sfrc-post f.h5 -o report --set report=effective-table
  exit: 1
  stderr: [f.h5, wrong kind, effective]
  absent: ["{tmp}/report"]

- name: post_delamination_wrong_kind
  run: sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml -o mf.h5 -q && {bin}/sfrc-post mf.h5 -o report --set report=delamination
  exit: 1
  stderr: [mf.h5, wrong kind, run]
  absent: ["{tmp}/report"]

- name: post_delamination_unknown_correction
  run: sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml -o mf.h5 -q && {bin}/sfrc-post mf.h5 -o report --set report=delamination --set correction=williams
  exit: 1
  stderr: [correction, williams, isotropic]
  absent: ["{tmp}/report"]
