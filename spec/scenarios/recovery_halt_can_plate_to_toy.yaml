# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_halt_can_plate_to_toy
kind: recovery
description: '''put the can on the plate'' is stopped by voice 4.6 s into it; then ''pick up the toy''
  must complete from wherever the arm was left, retracting first and putting down anything it holds. Written
  by tools/recovery_scenarios.py.'
scene:
  seed: 211
  objects:
  - can
  - toy
  - basket
  - plate
max_seconds: 90
timeline:
- at: 0.5
  say: Now put the can on the plate, please.
  label: first
- when: acting
  delay: 4.6
  say: Stop.
  label: stop
- delay: 1.2
  say: Could you pick up the toy?
  label: second
expect:
- type: halted
  after: stop
  within_ticks: 2
  stopped_within_s: 1.0
- type: task_completed
  after: second
  task: pick up the toy
  end_spoken: true
  within_s: 45
