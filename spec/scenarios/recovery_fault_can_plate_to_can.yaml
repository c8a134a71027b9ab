# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_fault_can_plate_to_can
kind: recovery
description: '''put the can on the plate'' is ended by a robot fault 2.2 s into it; then ''pick up the
  can'' must complete from wherever the arm was left, retracting first and putting down anything it holds.
  Written by tools/recovery_scenarios.py.'
scene:
  seed: 245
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
  delay: 2.2
  fault: joint encoder read error
  label: fault
- delay: 1.0
  say: Now pick up the can, please.
  label: second
expect:
- type: task_completed
  after: second
  task: pick up the can
  end_spoken: true
  within_s: 45
