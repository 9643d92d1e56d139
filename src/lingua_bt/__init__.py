"""lingua-bt: teach a robot new tasks in plain English.

An instruction is parsed into semantic frames (``lingua_bt.language``), compiled into a py_trees
behaviour tree (``lingua_bt.trees``) and run on a robot (``lingua_bt.domains``) by a dialogue
session (``lingua_bt.dialogue.Session``), the one facade every interface uses.
"""

__version__ = "0.1.0"
