name: estop_input_during_action
kind: estop_input
description: >
  The e-stop button (no model involved) stops the arm within one tick; after a reset the
  robot waits for a new instruction.
scene: {seed: 91, objects: [can, toy, basket]}
max_seconds: 15
timeline:
  - {at: 0.5, say: "Pick up the can.", label: act}
  - {when: acting, delay: 1.5, estop: true, label: estop}
  - {delay: 1.0, estop_reset: true, label: reset}
expect:
  - {type: estop_stopped, after: estop, within_ticks: 1}
