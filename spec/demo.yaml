# The `vita-e demo` session (one continuous run; see vita_e/scenario/demo.py).
name: demo
kind: demo
description: >
  a question, an action, a question during the action, a switch to a second task
  (with retraction), a stop, and a final task to completion with [END] (it too retracts
  first, from where the stop left the arm).
scene: {seed: 0, objects: [can, toy, basket, plate]}
max_seconds: 90
settle_seconds: 1.5
timeline:
  - {at: 0.5, say: "What do you see on the table?", label: question}
  - {when: idle, delay: 0.5, say: "Please put the toy in the basket.", label: first_task}
  - {when: acting, delay: 2.0, say: "What are you doing right now?", label: question_while_acting}
  - {when: acting, delay: 2.0, say: "Forget that, pick up the can instead.", label: switch}
  - {when: acting, delay: 0.8, say: "Stop!", label: stop}
  - {when: idle, delay: 1.0, say: "Okay, go on and pick up the can.", label: final_task}
expect:
  - {type: answered, after: question, within_s: 1.0}
  - {type: answered_while_acting, after: question_while_acting, within_s: 1.0}
  - {type: switched, after: switch, task: "pick up the can", within_s: 10}
  - {type: halted, after: stop, within_ticks: 2, stopped_within_s: 1.0}
  - {type: task_completed, after: final_task, task: "pick up the can", end_spoken: true, within_s: 40}
