# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_done_can_to_can_plate
kind: recovery
description: '''pick up the can'' is completed (the object stays in the gripper); then ''put the can on
  the plate'' must complete from wherever the arm was left, retracting first and putting down anything
  it holds. Written by tools/recovery_scenarios.py.'
scene:
  seed: 250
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
  say: Put the can on the plate.
  label: second
expect:
- type: task_completed
  after: first
  task: pick up the can
  end_spoken: true
  within_s: 30
- type: task_completed
  after: second
  task: put the can on the plate
  end_spoken: true
  within_s: 45
