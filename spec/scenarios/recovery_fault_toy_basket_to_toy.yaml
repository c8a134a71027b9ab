# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_fault_toy_basket_to_toy
kind: recovery
description: '''put the toy in the basket'' is ended by a robot fault 1.0 s into it; then ''pick up the
  toy'' must complete from wherever the arm was left, retracting first and putting down anything it holds.
  Written by tools/recovery_scenarios.py.'
scene:
  seed: 240
  objects:
  - can
  - toy
  - basket
  - plate
max_seconds: 90
timeline:
- at: 0.5
  say: Now put the toy in the basket, please.
  label: first
- when: acting
  delay: 1.0
  fault: gripper force sensor glitch
  label: fault
- delay: 1.0
  say: Could you pick up the toy?
  label: second
expect:
- type: task_completed
  after: second
  task: pick up the toy
  end_spoken: true
  within_s: 45
