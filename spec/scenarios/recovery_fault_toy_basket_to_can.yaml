# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_fault_toy_basket_to_can
kind: recovery
description: '''put the toy in the basket'' is ended by a robot fault 4.6 s into it; then ''pick up the
  can'' must complete from wherever the arm was left, retracting first and putting down anything it holds.
  Written by tools/recovery_scenarios.py.'
scene:
  seed: 239
  objects:
  - can
  - toy
  - basket
  - plate
max_seconds: 90
timeline:
- at: 0.5
  say: Could you put the toy in the basket?
  label: first
- when: acting
  delay: 4.6
  fault: controller link timeout
  label: fault
- delay: 1.0
  say: Please pick up the can.
  label: second
expect:
- type: task_completed
  after: second
  task: pick up the can
  end_spoken: true
  within_s: 45
