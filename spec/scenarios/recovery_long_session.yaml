name: recovery_long_session
kind: recovery
description: >
  Over two minutes of mixed talk at irregular times: a question, a task, side talk while it
  runs, a switch, a question during the switched task, a spoken stop carrying the toy, a task
  from where it stopped, the e-stop and its reset, a task after it, a check-in, and a last
  task that must complete. Every new task starts from wherever the arm was left.
scene: {seed: 303, objects: [can, toy, basket, plate]}
max_seconds: 200
settle_seconds: 2.0
timeline:
  - {at: 0.7, say: "Hi there, what can you see on the table?", label: look}
  - {when: idle, delay: 2.3, say: "Could you pick up the can?", label: can}
  - {when: acting, delay: 1.7, say: "I think the game starts at eight tonight.", label: side_talk}
  - {delay: 1.1, say: "Actually, put the toy in the basket instead.", label: switch}
  - {when: acting, delay: 2.9, say: "What are you doing right now?", label: question}
  - {delay: 3.1, say: "Stop right there.", label: stop}
  - {delay: 2.6, say: "Okay, put the can on the plate please.", label: plate}
  - {when: acting, delay: 3.7, estop: true, label: estop}
  - {delay: 2.2, estop_reset: true, label: reset}
  - {delay: 1.3, say: "Pick up the toy.", label: toy}
  - {when: acting, delay: 1.9, say: "Sorry, not you, I was talking to my brother.", label: aside}
  - {when: idle, delay: 4.1, say: "Thanks. Now put the toy in the basket, please.", label: basket}
  - {when: acting, delay: 2.4, say: "Are you done yet?", label: checkin}
  - {when: idle, delay: 3.3, say: "Great. Last one: put the can on the plate.", label: last}
expect:
  - {type: answered, after: look, within_s: 1.0}
  - {type: ignored, after: side_talk}
  - {type: switched, after: switch, task: "put the toy in the basket", within_s: 10}
  - {type: answered_while_acting, after: question, within_s: 1.0, min_progress: 0.5}
  - {type: halted, after: stop, within_ticks: 2, stopped_within_s: 1.0}
  - {type: estop_stopped, after: estop, within_ticks: 1}
  - {type: task_completed, after: toy, task: "pick up the toy", end_spoken: true, within_s: 45}
  - {type: task_completed, after: basket, task: "put the toy in the basket", end_spoken: true, within_s: 45}
  - {type: task_completed, after: last, task: "put the can on the plate", end_spoken: true, within_s: 45}
