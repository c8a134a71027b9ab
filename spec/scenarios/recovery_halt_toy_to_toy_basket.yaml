# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_halt_toy_to_toy_basket
kind: recovery
description: '''pick up the toy'' is stopped by voice 4.6 s into it; then ''put the toy in the basket''
  must complete from wherever the arm was left, retracting first and putting down anything it holds. Written
  by tools/recovery_scenarios.py.'
scene:
  seed: 207
  objects:
  - can
  - toy
  - basket
  - plate
max_seconds: 90
timeline:
- at: 0.5
  say: Could you pick up the toy?
  label: first
- when: acting
  delay: 4.6
  say: Stop.
  label: stop
- delay: 1.2
  say: Please put the toy in the basket.
  label: second
expect:
- type: halted
  after: stop
  within_ticks: 2
  stopped_within_s: 1.0
- type: task_completed
  after: second
  task: put the toy in the basket
  end_spoken: true
  within_s: 45
