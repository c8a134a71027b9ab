# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_fault_can_plate_to_toy
kind: recovery
description: '''put the can on the plate'' is ended by a robot fault 4.6 s into it; then ''pick up the
  toy'' must complete from wherever the arm was left, retracting first and putting down anything it holds.
  Written by tools/recovery_scenarios.py.'
scene:
  seed: 247
  objects:
  - can
  - toy
  - basket
  - plate
max_seconds: 90
timeline:
- at: 0.5
  say: Put the can on the plate.
  label: first
- when: acting
  delay: 4.6
  fault: controller link timeout
  label: fault
- delay: 1.0
  say: Now pick up the toy, please.
  label: second
expect:
- type: task_completed
  after: second
  task: pick up the toy
  end_spoken: true
  within_s: 45
