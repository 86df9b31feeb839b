"""ROS-free crowd simulator, scenario suite, drivers, metrics and evaluation.

The pieces, bottom up:

* :mod:`.world` -- one episode: a unicycle robot on a path among ORCA humans (pyrvo).
* :mod:`.reward` -- the DR-MPC reward, term by term (docs/background.md, section 4).
* :mod:`.scenarios` -- YAML scenario files and the paper's 27-scenario suite.
* :mod:`.rollout` -- vectorised unicycle rollouts and path errors for planners.
* :mod:`.mpc`, :mod:`.expert`, :mod:`.drivers` -- the Teach & Repeat stand-in
  tracker, the privileged sampling-MPC expert, and the driver interface
  (including the data-collection mix and learned policies).
* :mod:`.metrics`, :mod:`.evaluate`, :mod:`.collect`, :mod:`.plots`, :mod:`.cli`.
"""

from .config import SimConfig  # noqa: F401
from .world import World  # noqa: F401
from .scenarios import Scenario, load_scenarios, suite_path  # noqa: F401
