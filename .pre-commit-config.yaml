# The same ruff and mypy as requirements.lock (keep the revs in step with the lock).
# Install with `pre-commit install`; CI runs `make lint`, which uses the locked tools directly.
repos:
  - repo: https://github.com/astral-sh/ruff-pre-commit
    rev: v0.17.5
    hooks:
      - id: ruff
        args: [--fix]
        files: ^(src|derivations|tests|benchmarks)/|^conftest\.py$
      - id: ruff-format
        files: ^(src|derivations|tests|benchmarks)/|^conftest\.py$
  - repo: local
    hooks:
      - id: mypy
        name: mypy (the locked one, from .venv)
        entry: .venv/bin/mypy
        language: system
        pass_filenames: false
        files: ^src/
