# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_fault_can_to_toy_basket
kind: recovery
description: '''pick up the can'' is ended by a robot fault 1.0 s into it; then ''put the toy in the basket''
  must complete from wherever the arm was left, retracting first and putting down anything it holds. Written
  by tools/recovery_scenarios.py.'
scene:
  seed: 236
  objects:
  - can
  - toy
  - basket
  - plate
max_seconds: 90
timeline:
- at: 0.5
  say: Could you pick up the can?
  label: first
- when: acting
  delay: 1.0
  fault: gripper force sensor glitch
  label: fault
- delay: 1.0
  say: Please put the toy in the basket.
  label: second
expect:
- type: task_completed
  after: second
  task: put the toy in the basket
  end_spoken: true
  within_s: 45
