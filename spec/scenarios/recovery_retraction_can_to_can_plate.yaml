# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_retraction_can_to_can_plate
kind: recovery
description: '''pick up the can'' is switched to ''put the toy in the basket'' 3.4 s into it, and during
  that retraction switched again; then ''put the can on the plate'' must complete from wherever the arm
  was left, retracting first and putting down anything it holds. Written by tools/recovery_scenarios.py.'
scene:
  seed: 226
  objects:
  - can
  - toy
  - basket
  - plate
max_seconds: 90
timeline:
- at: 0.5
  say: Now pick up the can, please.
  label: first
- when: acting
  delay: 3.4
  say: Actually, put the toy in the basket instead.
  label: switch
- when: retracting
  delay: 0.3
  say: 'No, wait: put the can on the plate.'
  label: second
expect:
- type: task_completed
  after: second
  task: put the can on the plate
  end_spoken: true
  within_s: 45
