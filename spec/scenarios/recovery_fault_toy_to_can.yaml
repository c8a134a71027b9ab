# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_fault_toy_to_can
kind: recovery
description: '''pick up the toy'' is ended by a robot fault 3.4 s into it; then ''pick up the can'' must
  complete from wherever the arm was left, retracting first and putting down anything it holds. Written
  by tools/recovery_scenarios.py.'
scene:
  seed: 242
  objects:
  - can
  - toy
  - basket
  - plate
max_seconds: 90
timeline:
- at: 0.5
  say: Now pick up the toy, please.
  label: first
- when: acting
  delay: 3.4
  fault: camera frame lost
  label: fault
- delay: 1.0
  say: Could you pick up the can?
  label: second
expect:
- type: task_completed
  after: second
  task: pick up the can
  end_spoken: true
  within_s: 45
