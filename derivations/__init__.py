"""The paper's mathematics, one module per chapter; see each module's docstring."""
