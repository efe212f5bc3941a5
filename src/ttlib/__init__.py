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
simulation  rolling trajectories (:func:`simulate`, :class:`Trajectory`) (a package)
sliding     the rolling and sliding top with friction (viscous, Coulomb regularised or with stick and slip, Coulomb-Contensou) (a package)
validation  the argument checks (finite, z, pole, sign, mu, angle), written once
potential   the effective potential: g, V, its coefficients and N form, dV/dtheta, h, d2V/dz2 (a package)
separation  quadratures of the separation equation: turning points, periods, motion (a package)
special     special motions (vertical rotations, precessions, pendulum types)
lagrange    the Lagrange top and its exact elliptic solution (a package)
limits      the limits in which the rolling top becomes a Lagrange top
atlas       the phase-space atlas: minimal surface, special curves, cusp surface, classification (a package)
gallery     the paper's letters as real, simulated motions
friction    normal force and the friction cone along rolling motions
stability   stationary rolling motions and their stability (a package)
asymptotics the sliding top's gliding-free states, thresholds and stability (a package)
inversion   the inverting top, its instantaneous integrals and the nutation comparison
inversion_map  outcome maps of the sliding top: many runs at once (vectorised Dormand-Prince; a package)
cohen       Cohen's (1977) top, initial state and friction law, with readings of his figures
symbolic    sympy derivations used by the book and the tests
kane        an independent derivation by Kane's method (sympy.physics.mechanics)
derivation_cache  the on-disk cache of the slow derivations
errata      every formula of the paper with its computed verdict (a package: records, exact checks, numeric claims)
drawing     figures of the top itself
animation   animations of the top (plotly frames): the body on the table, the inversion, the gallery
presentation  book-only presentation (MyST tables); the top floor, imported by no module (a package)
sweep       a function over a parameter grid on any executor (processes, dask), as an xarray Dataset
"""
from .kinematics import euler_to_vector, vector_to_euler
from .simulation import Trajectory
from .sliding import SlidingTrajectory
from .top import DEFAULT_TOP, TippeTop

__all__ = ["TippeTop", "DEFAULT_TOP", "Trajectory", "SlidingTrajectory",
           "euler_to_vector", "vector_to_euler"]
__version__ = "0.1.0"
