# The docs site: `make docs` builds it into site/, `make docs-serve` serves it on 127.0.0.1:8001;
# tests/docs builds it with --strict (no broken link, anchor or reference) and runs its examples.
site_name: ballthrow
site_description: Thrown balls in MuJoCo - baseball, soccer and cricket as plugins
docs_dir: docs
site_dir: site
strict: true
use_directory_urls: true
exclude_docs: |
  /more/README.md
hooks:
  - scripts/mkdocs_hooks.py   # the CLI and API pages, the README's sections, renders/ and examples/ served
theme:
  name: material
  features:
    - navigation.sections
    - navigation.indexes
    - navigation.top
    - content.code.copy
    - search.highlight
  palette:
    - scheme: default
      primary: indigo
markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.highlight
  - pymdownx.details
plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: sphinx
            show_source: false
            show_signature_annotations: true
            separate_signature: true
            members_order: source
            show_if_no_docstring: false
            filters: ["!^_"]
validation:
  nav:
    omitted_files: warn
    not_found: warn
  links:
    not_found: warn
    anchors: warn
    unrecognized_links: warn
    absolute_links: info
nav:
  - Home: index.md
  - Install: install.md
  - Tutorials:
      - tutorials/index.md
      - Your first pitch: tutorials/first-pitch.md
      - Replaying a Statcast day: tutorials/statcast-day.md
      - An ensemble and a sweep: tutorials/ensemble-sweep.md
      - The pitcher game and the workbench: tutorials/games.md
      - Writing your own sport: tutorials/own-sport.md
      - Training a catcher: tutorials/train-catcher.md
      - Notebooks: tutorials/notebooks.md
  - Gallery: gallery.md
  - User guide:
      - Pitch files: guide/pitch-files.md
      - Video: guide/video.md
      - Ensembles: guide/ensembles.md
      - Sweeps: sweep.md
      - The pitcher game: apps/pitcher-game.md
      - The workbench: apps/workbench.md
      - Python API and architecture: guide/python-api.md
  - Physics:
      - The model: physics/model.md
      - The bounce: bounce.md
      - Reproducing the paper: paper.md
      - Reliability: reliability.md
  - Sports:
      - Baseball:
          - The baseball model: baseball-model.md
          - The umpire and Statcast: sports/umpire-statcast.md
          - Pitch design: pitch-design.md
          - Robots: robots.md
          - Robots that learn (Gymnasium): guide/envs.md
      - Soccer: soccer-model.md
      - Cricket: cricket-model.md
      - Writing your own sport: plugins.md
  - Reference:
      - API:
          - reference/api/index.md
          - ballthrow: reference/api/ballthrow.md
          - The plugin API: reference/api/plugins.md
      - CLI: reference/cli.md
      - Commands at a glance: reference/commands.md
      - The web API contract: web.md
      - Layout: reference/layout.md
      - The docs and their tests: reference/docs-site.md
  - Benchmarks: benchmarks.md
  - Changelog: changelog.md
