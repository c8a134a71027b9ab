"""The server-client split: the dual-model core as a websocket service (``vita-e serve``),
a 20 Hz robot client (``vita-e client``), and an openpi-compatible policy endpoint."""
