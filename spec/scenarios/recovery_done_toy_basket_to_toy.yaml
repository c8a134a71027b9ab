# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_done_toy_basket_to_toy
kind: recovery
description: '''put the toy in the basket'' is completed; then ''pick up the toy'' must complete from
  wherever the arm was left, retracting first and putting down anything it holds. Written by tools/recovery_scenarios.py.'
scene:
  seed: 252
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
- when: idle
  delay: 1.0
  say: Please pick up the toy.
  label: second
expect:
- type: task_completed
  after: first
  task: put the toy in the basket
  end_spoken: true
  within_s: 30
- type: task_completed
  after: second
  task: pick up the toy
  end_spoken: true
  within_s: 45
