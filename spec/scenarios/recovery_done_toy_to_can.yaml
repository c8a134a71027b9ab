# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_done_toy_to_can
kind: recovery
description: '''pick up the toy'' is completed (the object stays in the gripper); then ''pick up the can''
  must complete from wherever the arm was left, retracting first and putting down anything it holds. Written
  by tools/recovery_scenarios.py.'
scene:
  seed: 254
  objects:
  - can
  - toy
  - basket
  - plate
max_seconds: 90
timeline:
- at: 0.5
  say: Could you pick up the toy?
  label: first
- when: idle
  delay: 1.0
  say: Please pick up the can.
  label: second
expect:
- type: task_completed
  after: first
  task: pick up the toy
  end_spoken: true
  within_s: 30
- type: task_completed
  after: second
  task: pick up the can
  end_spoken: true
  within_s: 45
