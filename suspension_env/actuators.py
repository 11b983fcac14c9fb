"""The devices under their earlier module name: :mod:`suspension_env.devices` re-exported.

New code imports from :mod:`suspension_env.devices` (one module per device) and
:mod:`suspension_env.action_maps` (the command formulas, Ahn et al. 2023 eq (31), Sohn et al. 2004
eq (55)).
"""

from suspension_env.devices import *  # noqa: F403 - the earlier public names, unchanged
from suspension_env.devices import __all__  # noqa: F401
