# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_done_can_to_toy
kind: recovery
description: '''pick up the can'' is completed (the object stays in the gripper); then ''pick up the toy''
  must complete from wherever the arm was left, retracting first and putting down anything it holds. Written
  by tools/recovery_scenarios.py.'
scene:
  seed: 249
  objects:
  - can
  - toy
  - basket
  - plate
max_seconds: 90
timeline:
- at: 0.5
  say: Please pick up the can.
  label: first
- when: idle
  delay: 1.0
  say: Pick up the toy.
  label: second
expect:
- type: task_completed
  after: first
  task: pick up the can
  end_spoken: true
  within_s: 30
- type: task_completed
  after: second
  task: pick up the toy
  end_spoken: true
  within_s: 45
