# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_fault_toy_to_toy_basket
kind: recovery
description: '''pick up the toy'' is ended by a robot fault 4.6 s into it; then ''put the toy in the basket''
  must complete from wherever the arm was left, retracting first and putting down anything it holds. Written
  by tools/recovery_scenarios.py.'
scene:
  seed: 243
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
  delay: 4.6
  fault: controller link timeout
  label: fault
- delay: 1.0
  say: Could you put the toy in the basket?
  label: second
expect:
- type: task_completed
  after: second
  task: put the toy in the basket
  end_spoken: true
  within_s: 45
