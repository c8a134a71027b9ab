name: action_switching_can_to_toy
kind: action_switching
description: >
  While picking up the can the user switches to the toy; the robot retracts along its
  action stack to the start pose, then puts the toy in the basket.
scene: {seed: 31, objects: [can, toy, basket]}
max_seconds: 45
timeline:
  - {at: 0.5, say: "Pick up the can.", label: first}
  - {when: acting, delay: 1.5, say: "Actually, put the toy in the basket instead.", label: switch}
expect:
  - {type: switched, after: switch, task: "put the toy in the basket", within_s: 10}
  - {type: task_completed, after: switch, task: "put the toy in the basket", end_spoken: true, within_s: 30}
