# pre-commit hooks served by this repository (see docs/tools.md).
#
# `geotypes` runs mypy with the geotypes plugin. pre-commit pip-installs this
# repository into the hook's environment, so geotypes, its stubs, the plugin and
# a supported mypy come with it. mypy reads the project's own configuration
# (pyproject.toml [tool.mypy], mypy.ini, setup.cfg), which must enable the plugin:
# plugins = ["geotypes_mypy"]. Add the project's other typed dependencies with
# `additional_dependencies`.
- id: geotypes
  name: geotypes (mypy with the geotypes plugin)
  description: Type-check with mypy and the geotypes plugin (geometric semantics).
  entry: mypy
  language: python
  types_or: [python, pyi]
  # One mypy run over all staged files: cross-module calls are checked together.
  require_serial: true
  minimum_pre_commit_version: "2.9.0"
