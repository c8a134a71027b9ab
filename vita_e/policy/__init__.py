"""Models behind the core: the controller and the action expert (the control language they
speak is the core's own: vita_e.fsm.control_language).

Importing this package does not import torch; the torch models live in their own modules.
"""
