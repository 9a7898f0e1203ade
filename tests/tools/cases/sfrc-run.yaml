# Cases of tests/tools/test_cli.cpp; see tests/tools/README.md for the keys.
- name: run_dry_run_quickstart
  # --set replaces the sweep's voxels: 48 planned for seed 3, 96 nowhere.
  run: >-
    sfrc-run {data}/../pipelines/quickstart.yaml --dry-run --workdir w --set voxels=[32,48] > plan.txt &&
    grep -q "estimated" plan.txt && grep -q "grid\[seed=3 voxels=48\]" plan.txt && ! grep -q "voxels=96\]" plan.txt
  creates: ["{tmp}/plan.txt"]
  absent: ["{tmp}/w"]

- name: run_dry_run_bending_pipelines_check_every_step
  # Each tool checks its step's configuration (bending scene, links on the fibres' surface, the
  # bending report's reference row and cut plane), at the reduced sizes and at the paper's.
  run: >-
    sfrc-run {data}/../pipelines/bending-single.yaml --dry-run --workdir w > single.txt &&
    {bin}/sfrc-run {data}/../pipelines/bending-multi.yaml --dry-run --workdir w --set particles=400000 > multi.txt &&
    sh -c 'grep -q "dem *sfrc-dem" single.txt && grep -q "report *sfrc-post" multi.txt && grep -q "estimated" multi.txt'
  absent: ["{tmp}/w"]

- name: run_dry_run_dcb_resolution_with_the_paper_size
  # The dcb-resolution.yaml header's command: the paper's 400,000 particles zipped with their strength.
  run: >-
    sfrc-run {data}/../pipelines/dcb-resolution.yaml --dry-run --workdir w --set 'particles=[5000,400000]'
    --set 'strength=[170 MPa,3160 MPa]' > plan.txt &&
    grep -q "dem\[particles=400000 strength=3160 MPa\]" plan.txt && grep -q "estimated" plan.txt
  absent: ["{tmp}/w"]

- name: run_missing_pipeline
  run: sfrc-run nowhere.yaml
  exit: 1
  stderr: [nowhere.yaml, no such file]
  absent: ["{tmp}/runs"]

- name: run_unknown_parameter_override
  run: sfrc-run {data}/../pipelines/quickstart.yaml --dry-run --set voxles=[8]
  exit: 1
  stderr: [voxles, unknown parameter, voxels]
  absent: ["{tmp}/runs"]

- name: run_dry_run_els_quasi_static
  # The els.yaml header's quasi-static variant: keys removed with ~, the sweep dropped.
  run: >-
    sfrc-run {data}/../pipelines/els.yaml --dry-run --workdir w --set sweep=~ --set steps.dem.with.solver=quasi-static
    --set steps.dem.with.explicit=~ --set steps.dem.with.loading=~ --set 'steps.dem.with.linear={solver: direct}'
    --set 'steps.dem.with.quasi_static={control: dissipation, increments: 5}' > plan.txt && grep -q "5 jobs" plan.txt

- name: run_remove_a_parameter
  run: sfrc-run {data}/../pipelines/els.yaml --dry-run --set periods=~
  exit: 1
  stderr: [periods, only the keys of a step or the sweep can be removed]
  absent: ["{tmp}/runs"]

- name: run_dry_run_checks_the_tools_configurations
  # --dry-run asks every job's tool (--check --estimate): a configuration the run would refuse
  # is refused before anything runs.
  run: sfrc-run {data}/../pipelines/quickstart.yaml --dry-run --workdir w --set steps.fft.with.scheme=eyre-miltn
  exit: 1
  stderr: [steps.fft.with, eyre-miltn, "did you mean 'eyre-milton'"]
  absent: ["{tmp}/w"]

# Found by tests/fuzz/fuzz_config: a node of the wrong type ended in yaml-cpp's exception
# (terminate) instead of an error naming the field.
- name: run_gather_is_not_a_boolean
  files: {p.yaml: "name: t\nsteps:\n  a: {tool: sfrc-meanfield, gather: trud}\n"}
  run: sfrc-run p.yaml --workdir w
  exit: 1
  stderr: [steps.a.gather, trud, true or false]
  absent: ["{tmp}/w"]

- name: run_tool_is_a_map
  files: {p.yaml: "name: t\nsteps:\n  a: {tool: {x: 1}}\n"}
  run: sfrc-run p.yaml --workdir w
  exit: 1
  stderr: [p.yaml, "line 3", malformed pipeline]
  absent: ["{tmp}/w"]

# Bad paths end in a clear error, never an abort, and create nothing.
- name: run_tool_is_a_path
  files: {p.yaml: "name: t\nsteps:\n  a: {tool: /bin/sh}\n"}
  run: sfrc-run p.yaml --workdir w
  exit: 1
  stderr: [steps.a.tool, /bin/sh, not a tool name]
  absent: ["{tmp}/w", "/bin/sh/"]

- name: run_workdir_is_a_file
  files: {wf: "x"}
  run: sfrc-run {data}/../pipelines/quickstart.yaml --workdir wf
  exit: 1
  stderr: ["--workdir", wf, not a folder]

- name: run_pipeline_is_a_folder
  run: sfrc-run {tmp}
  exit: 1
  stderr: [a folder, not a pipeline file]

- name: run_two_runs_on_one_folder
  # A second sfrc-run on the work folder of a running one refuses (before, both ran every job).
  files: {p.yaml: "name: t\nsteps:\n  pack: {tool: sfrc-pack, with: {particles: 10000, periodic: true}}\n"}
  run: >-
    sfrc-run --version > /dev/null && sh -c '{bin}/sfrc-run p.yaml --workdir w -q & first=$!; sleep 0.3;
    {bin}/sfrc-run p.yaml --workdir w -q; second=$?; wait $first; test $? -eq 0 && test $second -eq 1'
  stderr: ["--workdir", another sfrc-run is running in this folder]

- name: run_broken_cached_output_runs_again
  # A recorded output that is not a whole file (here truncated) is not served from the cache.
  files: {p.yaml: "name: t\nsteps:\n  fibres: {tool: sfrc-fibres}\n"}
  run: >-
    sfrc-run p.yaml --workdir w -q && sh -c 'for f in w/fibres/*/fibres.h5; do : > "$f"; done; {bin}/sfrc-run p.yaml --workdir w'
  stderr: [not a whole sfrc file, "1 steps ran, 0 were cached"]

- name: run_pipeline_name_is_a_path
  files: {p.yaml: "name: ../../../x\nsteps:\n  fibres: {tool: sfrc-fibres}\n"}
  run: sfrc-run p.yaml
  exit: 1
  stderr: [name, ../../../x, not a plain folder name]
  absent: ["{tmp}/runs", "{tmp}/../../x"]

- name: run_sweep_is_not_a_mapping
  files: {p.yaml: "name: t\nparameters: {seed: [1, 2]}\nsweep: seed\nsteps:\n  fibres: {tool: sfrc-fibres, with: {seed: \"${seed}\"}}\n"}
  run: sfrc-run p.yaml --dry-run
  exit: 1
  stderr: [sweep, a sweep is a mapping]

- name: run_step_given_twice
  files: {p.yaml: "name: t\nsteps:\n  fibres: {tool: sfrc-fibres}\n  fibres: {tool: sfrc-fibres, with: {seed: 2}}\n"}
  run: sfrc-run p.yaml --dry-run
  exit: 1
  stderr: [steps.fibres, given twice]

- name: run_ctrl_c_is_an_interruption
  # Ctrl-C signals the whole process group (setsid gives sfrc-run one of its own here): the step
  # it was running dies by the signal too, and that is an interruption, not "step failed".
  files: {p.yaml: "name: t\nsteps:\n  pack: {tool: sfrc-pack, with: {particles: 40000, periodic: true}}\n"}
  run: >-
    sfrc-run --version > /dev/null && sh -c 'setsid {bin}/sfrc-run p.yaml --workdir w -q & pid=$!; sleep 1;
    /bin/kill -INT -- -$pid; wait $pid; test $? -eq 1'
  stderr: [interrupted, run the same command again to resume]
