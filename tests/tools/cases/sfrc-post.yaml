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

# The output folder: only a new, an empty or an earlier sfrc-post report folder is replaced.
- name: post_output_is_the_working_folder
  files: {t.yaml: "report: effective-table\n", keep.txt: "data"}
  run: sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml -o mf.h5 -q && {bin}/sfrc-post t.yaml mf.h5 -o .
  exit: 1
  stderr: ["-o", working folder, earlier sfrc-post report]
  creates: ["{tmp}/keep.txt", "{tmp}/mf.h5", "{tmp}/t.yaml"]

- name: post_output_is_a_file
  files: {t.yaml: "report: effective-table\n", notes.txt: "my notes"}
  run: sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml -o mf.h5 -q && {bin}/sfrc-post t.yaml mf.h5 -o notes.txt
  exit: 1
  stderr: [notes.txt, not a folder]
  creates: ["{tmp}/notes.txt"]

- name: post_output_holds_other_files
  files: {t.yaml: "report: effective-table\n"}
  run: sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml -o mf.h5 -q && mkdir mine && echo 1,2 > mine/data.csv && {bin}/sfrc-post t.yaml mf.h5 -o mine
  exit: 1
  stderr: [mine, not an sfrc-post report]
  creates: ["{tmp}/mine/data.csv"]
  absent: ["{tmp}/mine/table.csv"]

- name: post_output_holds_an_input
  files: {t.yaml: "report: effective-table\n"}
  run: sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml -o mf.h5 -q && mkdir out && mv mf.h5 out/ && {bin}/sfrc-post t.yaml out/mf.h5 -o out
  exit: 1
  stderr: [out, holds the input]
  creates: ["{tmp}/out/mf.h5"]

- name: post_replaces_its_own_report
  files: {t.yaml: "report: effective-table\n"}
  run: >-
    sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml -o mf.h5 -q && {bin}/sfrc-post t.yaml mf.h5 -o report -q &&
    echo stale > report/table.md && {bin}/sfrc-post t.yaml mf.h5 -o report -q && ! grep -q stale report/table.md
  creates: ["{tmp}/report/table.md", "{tmp}/report/.sfrc-post-report"]

- name: post_wrong_kind_names_it_with_its_article
  run: sfrc-fibres -o f.h5 -q && {bin}/sfrc-post f.h5 -o report --set report=effective-table
  exit: 1
  stderr: ["must be an 'effective' file"]
  absent: ["{tmp}/report"]
