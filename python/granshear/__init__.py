"""granshear: sheared granular gases from Python.

The discrete element kernel (frictional, inelastic discs between bumpy walls or with
Lees-Edwards images), the scene reader of the ``granshear`` command line, and the kinetic
theory of Saitoh (2006), chapters 5-8. See docs/python.md.
"""

from granshear._granshear import *  # noqa: F401,F403
from granshear._granshear import __all__ as _native_all

__all__ = list(_native_all)
