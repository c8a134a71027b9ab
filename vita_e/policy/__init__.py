"""Models behind the core: the control language, the controller and the action expert.

Importing this package does not import torch; the torch models live in their own modules.
"""
