"""Suspension control: controllers attached to a plant by signal names, the closed loop as a model.

- :mod:`symveh.control.controllers`: :class:`PID` (filtered derivative),
  :class:`StateFeedback`, :class:`Skyhook` / :func:`groundhook`, :class:`SemiActiveSkyhook`;
- :mod:`symveh.control.loop`: :func:`close_loop` (and :func:`close_loops`, one
  controller per corner), the closed loop as a :class:`~symveh.model.Model` with
  exact transfer functions in the gains;
- :mod:`symveh.control.sampled`: :func:`simulate_sampled`, a static law run as a
  digital controller on the exact linear plant;
- :mod:`symveh.control.routh`: Routh-Hurwitz conditions;
- :mod:`symveh.control.lqr`: LQR gains through python-control.
"""

from symveh.control.controllers import PID, SemiActiveSkyhook, Skyhook, StateFeedback, groundhook
from symveh.control.loop import ClosedLoop, close_loop, close_loops
from symveh.control.lqr import lqr
from symveh.control.sampled import simulate_sampled

__all__ = ["PID", "ClosedLoop", "SemiActiveSkyhook", "Skyhook", "StateFeedback", "close_loop", "close_loops", "groundhook",
           "lqr", "simulate_sampled"]
