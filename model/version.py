"""Version of the model code (reported with every answer). No heavy imports."""

CODE_VERSION = "0.1.0"
