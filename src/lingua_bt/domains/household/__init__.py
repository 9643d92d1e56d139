"""The household robot in the VEIL-500 homes: kitchens and living rooms built from the corpus.

``Household(env="kitchen3")`` loads one of the 20 environments (or an environment file): the
objects and their states, the simulator's PDDL rules (repaired and fixed at load time), and
presents them as a domain like the others. The modules, in the order data flows:

* ``scene`` reads the XML files, ``naming`` turns object names into classes, types and parts,
  ``states`` and ``vocabulary`` say what the state names and class names mean;
* ``pddl_repair`` and ``rules`` make the PDDL readable by unified-planning's reader and executable;
* ``world`` is the simulated home (facts, controller instructions, nearness, time);
* ``relations`` shows the world to the knowledge base; ``skills`` are the primitives,
  ``actions`` carry them out tick by tick; ``domain`` puts it all together.
"""

from lingua_bt.domains.household.domain import Household

__all__ = ["Household"]
