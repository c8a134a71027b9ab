# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_fault_can_to_toy
kind: recovery
description: '''pick up the can'' is ended by a robot fault 2.2 s into it; then ''pick up the toy'' must
  complete from wherever the arm was left, retracting first and putting down anything it holds. Written
  by tools/recovery_scenarios.py.'
scene:
  seed: 237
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
  delay: 2.2
  fault: joint encoder read error
  label: fault
- delay: 1.0
  say: Please pick up the toy.
  label: second
expect:
- type: task_completed
  after: second
  task: pick up the toy
  end_spoken: true
  within_s: 45
