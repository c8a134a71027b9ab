# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_halt_toy_basket_to_can
kind: recovery
description: '''put the toy in the basket'' is stopped by voice 4.6 s into it; then ''pick up the can''
  must complete from wherever the arm was left, retracting first and putting down anything it holds. Written
  by tools/recovery_scenarios.py.'
scene:
  seed: 203
  objects:
  - can
  - toy
  - basket
  - plate
max_seconds: 90
timeline:
- at: 0.5
  say: Please put the toy in the basket.
  label: first
- when: acting
  delay: 4.6
  say: Stop.
  label: stop
- delay: 1.2
  say: Pick up the can.
  label: second
expect:
- type: halted
  after: stop
  within_ticks: 2
  stopped_within_s: 1.0
- type: task_completed
  after: second
  task: pick up the can
  end_spoken: true
  within_s: 45
