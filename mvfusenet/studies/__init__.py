"""The paper's ablation studies (Tables 2-4) rerun on synthetic data: ``mvfusenet ablate``."""
