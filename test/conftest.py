import sys
from pathlib import Path

import pytest
import torch

sys.path.insert(0, str(Path(__file__).parent))  # test helpers (synthetic.py)


@pytest.fixture(autouse=True)
def _seed_everything():
    torch.manual_seed(0)
    yield
