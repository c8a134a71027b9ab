"""Run by tests/server/test_openpi.py inside the openpi-client virtual environment (numpy<2):
openpi's own WebsocketClientPolicy against the VITA-E server. Prints one JSON line."""

import json
import sys

import numpy as np
from openpi_client.websocket_client_policy import WebsocketClientPolicy

port, image_file, state_file = int(sys.argv[1]), sys.argv[2], sys.argv[3]
policy = WebsocketClientPolicy(host="127.0.0.1", port=port)
meta = policy.get_server_metadata()
image, state = np.load(image_file), np.load(state_file)
out = policy.infer({"observation/image": image, "observation/state": state,
                    "prompt": "pick up the can"})
actions = out["actions"]
again = policy.infer({"observation/image": image, "observation/state": state,
                      "prompt": "could you grab the can for me"})["actions"]
try:
    policy.infer({"observation/image": image, "observation/state": state,
                  "prompt": "what is the weather like"})
    refused = ""
except RuntimeError as exc:
    refused = str(exc)
print(json.dumps({"numpy": np.__version__, "metadata": {k: meta[k] for k in sorted(meta)
                  if isinstance(meta[k], (int, float, str))},
                  "shape": list(actions.shape), "dtype": str(actions.dtype),
                  "finite": bool(np.all(np.isfinite(actions))),
                  "first_step_from_state": float(np.max(np.abs(actions[0] - state))),
                  "paraphrase_shape": list(again.shape), "refused": refused}))
