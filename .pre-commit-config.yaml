# Same checks as `make lint`, on the files a commit changes: `pre-commit install` once.
# Tools come from the project's locked environment (.venv), so local hooks call them there.
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff check
        entry: .venv/bin/ruff check --fix
        language: system
        types: [python]
      - id: ruff-format
        name: ruff format
        entry: .venv/bin/ruff format
        language: system
        types: [python]
      - id: snakefmt
        name: snakefmt
        entry: .venv/bin/snakefmt
        language: system
        files: (^Snakefile$|\.smk$)
      - id: clang-format
        name: clang-format (plugin sources)
        entry: clang-format -i
        language: system
        files: ^plugins/.*\.(cpp|h)$
