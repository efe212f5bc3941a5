"""ttlib: the rolling and sliding tippe top.

The companion library of the book *The Rolling Tippe Top*, which reproduces
and extends S.T. Glad, D. Petersson and S. Rauch-Wojciechowski, *Phase Space
of Rolling Solutions of the Tippe Top*, SIGMA 3 (2007) 041.

Modules
-------
top         the model's parameters (:class:`TippeTop`, :data:`DEFAULT_TOP`)
kinematics  frames, Euler angles and conversions between states
equations   vector and coordinate equations of the rolling top, contact force
integrals   Routh's D, Jellett's lambda, the energy E
simulation  rolling trajectories (:func:`simulate`, :class:`Trajectory`)
sliding     the rolling and sliding top with friction
symbolic    sympy derivations used by the book and the tests
drawing     figures of the top itself
"""
from .kinematics import euler_to_vector, vector_to_euler
from .simulation import Trajectory
from .sliding import SlidingTrajectory
from .top import DEFAULT_TOP, TippeTop

__all__ = ["TippeTop", "DEFAULT_TOP", "Trajectory", "SlidingTrajectory",
           "euler_to_vector", "vector_to_euler"]
__version__ = "0.1.0"
