# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_estop_toy_to_toy_basket
kind: recovery
description: '''pick up the toy'' is e-stopped 4.6 s into it, then reset; then ''put the toy in the basket''
  must complete from wherever the arm was left, retracting first and putting down anything it holds. Written
  by tools/recovery_scenarios.py.'
scene:
  seed: 219
  objects:
  - can
  - toy
  - basket
  - plate
max_seconds: 90
timeline:
- at: 0.5
  say: Please pick up the toy.
  label: first
- when: acting
  delay: 4.6
  estop: true
  label: estop
- delay: 1.0
  estop_reset: true
  label: reset
- delay: 0.8
  say: Put the toy in the basket.
  label: second
expect:
- type: estop_stopped
  after: estop
  within_ticks: 1
- type: task_completed
  after: second
  task: put the toy in the basket
  end_spoken: true
  within_s: 45
