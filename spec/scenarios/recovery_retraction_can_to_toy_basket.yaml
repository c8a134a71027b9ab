# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_retraction_can_to_toy_basket
kind: recovery
description: '''pick up the can'' is switched to ''pick up the toy'' 1.0 s into it, and during that retraction
  switched again; then ''put the toy in the basket'' must complete from wherever the arm was left, retracting
  first and putting down anything it holds. Written by tools/recovery_scenarios.py.'
scene:
  seed: 224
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
  delay: 1.0
  say: Actually, pick up the toy instead.
  label: switch
- when: retracting
  delay: 0.3
  say: 'No, wait: put the toy in the basket.'
  label: second
expect:
- type: task_completed
  after: second
  task: put the toy in the basket
  end_spoken: true
  within_s: 45
