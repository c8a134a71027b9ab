# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_fault_can_plate_to_toy_basket
kind: recovery
description: '''put the can on the plate'' is ended by a robot fault 3.4 s into it; then ''put the toy
  in the basket'' must complete from wherever the arm was left, retracting first and putting down anything
  it holds. Written by tools/recovery_scenarios.py.'
scene:
  seed: 246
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
  delay: 3.4
  fault: camera frame lost
  label: fault
- delay: 1.0
  say: Now put the toy in the basket, please.
  label: second
expect:
- type: task_completed
  after: second
  task: put the toy in the basket
  end_spoken: true
  within_s: 45
