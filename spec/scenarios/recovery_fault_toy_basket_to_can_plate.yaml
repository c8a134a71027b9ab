# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_fault_toy_basket_to_can_plate
kind: recovery
description: '''put the toy in the basket'' is ended by a robot fault 2.2 s into it; then ''put the can
  on the plate'' must complete from wherever the arm was left, retracting first and putting down anything
  it holds. Written by tools/recovery_scenarios.py.'
scene:
  seed: 241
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
  delay: 2.2
  fault: joint encoder read error
  label: fault
- delay: 1.0
  say: Could you put the can on the plate?
  label: second
expect:
- type: task_completed
  after: second
  task: put the can on the plate
  end_spoken: true
  within_s: 45
