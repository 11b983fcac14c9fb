# The documentation site: `mkdocs serve` (live preview) or `mkdocs build --strict` (.ci/run).
# Install the tools with the `docs` extra (in `dev` too).
site_name: suspension-env
site_description: >-
  Gymnasium benchmark for vehicle suspension control: published plants, ISO 8608 roads,
  semi-active and active actuators, ride metrics.
repo_name: suspension-env
strict: true
docs_dir: docs
exclude_docs: |
  hooks/
hooks:
  - docs/hooks/generated.py

theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - search.highlight

markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.highlight
  - pymdownx.inlinehilite
  - pymdownx.details

plugins:
  - search
  - autorefs
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: numpy
            # The docstrings cite with Sphinx roles (:class:`~a.b.C`) and Sphinx literal blocks;
            # this extension renders them as links where the target is documented, code where not.
            extensions:
              - docs/hooks/griffe_sphinx.py
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            show_signature_annotations: true
            separate_signature: true
            members_order: source
            filters: ["!^_"]
            heading_level: 2

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Environments:
      - TractorCabin-v0: envs/tractor-cabin.md
      - Macpherson-v0: envs/macpherson.md
      - QuarterCar-v0: envs/quarter-car.md
      - QuarterCarSemiActive-v0: envs/quarter-car-semi-active.md
      - FullCar-v0: envs/full-car.md
      - FullCarSemiActive-v0: envs/full-car-semi-active.md
      - QuarterCarPreview-v0: envs/quarter-car-preview.md
      - FullCarPreview-v0: envs/full-car-preview.md
  - Preview and context: preview.md
  - Evaluation protocol: evaluation.md
  - Reference controllers: controllers.md
  - Results:
      - Leaderboard: leaderboard.md
      - Generalisation: generalisation.md
      - Reproducing the papers: reproduce.md
  - Training:
      - Training an agent: training.md
      - rl-baselines3-zoo, Ray Tune, RLlib: integrations.md
  - Architecture: architecture.md
  - Speed: speed.md
  - API reference:
      - suspension_env: api/suspension_env.md
      - suspension_env.evaluation: api/evaluation.md
      - suspension_env.metrics: api/metrics.md
      - suspension_env.roads: api/roads.md
      - suspension_env.wrappers: api/wrappers.md
      - baselines: api/baselines.md
      - agents.training: api/training.md
      - agents.run_folder: api/run_folder.md
      - agents.residual: api/residual.md
      - agents.shield: api/shield.md
