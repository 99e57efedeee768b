# The documentation site (Debian's mkdocs): `mkdocs build --strict` (the ctest test docs_site) or
# `mkdocs serve` from the repository root. The pages live in docs/ in place; the command-line pages and the
# Python reference are generated (scripts/regen_docs.sh; docs/contributing.md).
site_name: snakesim
site_description: A planar snake robot tracking a head trajectory, its joints failing (Ariizumi et al.)
docs_dir: docs
site_dir: build/site
theme:
  name: mkdocs
  navigation_depth: 3
markdown_extensions:
  - toc:
      permalink: true
  - tables
  - fenced_code
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - The window: window.md
  - Live sessions: live_sessions.md
  - Scenarios: scenarios.md
  - Command line:
      - Running scenarios: command-line.md
      - Pictures and videos: pictures.md
      # generated: cli (scripts/gen_docs.py)
      - snakesim: cli/snakesim.md
      - run: cli/run.md
      - sweep: cli/sweep.md
      - table: cli/table.md
      - bench: cli/bench.md
      - soak: cli/soak.md
      - gui: cli/gui.md
      - render: cli/render.md
      - script: cli/script.md
      - plot: cli/plot.md
      - replay: cli/replay.md
      - reproduce: cli/reproduce.md
      - atlas: cli/atlas.md
      - tune: cli/tune.md
      - merge: cli/merge.md
      # end generated: cli
  - Python:
      - Using the module: python.md
      - Reference: python-api.md
  - File formats: file-formats.md
  - Model and equations: model.md
  - Failures and diagnosis:
      - Overview: failures.md
      - Failure modes: failure_modes.md
  - Tuning gains: tuning.md
  - Reproducing the paper:
      - Overview: reproduction.md
      - Report: reproduction/report.md
      - Summary: reproduction/summary.md
      - Controllers: reproduction/controllers.md
      - Tuning: reproduction/tuning.md
      - Failure modes: reproduction/failure_modes.md
      - Self-collision: reproduction/self_collision.md
      - Locked joint: reproduction/locked_joint.md
      - EKF accuracy: reproduction/ekf_accuracy.md
      - Diagnosis: reproduction/diagnosis.md
      - Atlas of Case 2: reproduction/atlas_case2/atlas.md
      - Atlas of Case 3: reproduction/atlas_case3/atlas.md
  - Cluster runs: cluster.md
  - Performance: performance.md
  - Architecture: architecture.md
  - Contributing: contributing.md
  - Changelog: changelog.md
