# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_fault_toy_to_can_plate
kind: recovery
description: '''pick up the toy'' is ended by a robot fault 1.0 s into it; then ''put the can on the plate''
  must complete from wherever the arm was left, retracting first and putting down anything it holds. Written
  by tools/recovery_scenarios.py.'
scene:
  seed: 244
  objects:
  - can
  - toy
  - basket
  - plate
max_seconds: 90
timeline:
- at: 0.5
  say: Pick up the toy.
  label: first
- when: acting
  delay: 1.0
  fault: gripper force sensor glitch
  label: fault
- delay: 1.0
  say: Now put the can on the plate, please.
  label: second
expect:
- type: task_completed
  after: second
  task: put the can on the plate
  end_spoken: true
  within_s: 45
