# Fresh held-out TEST set of user utterances for the VITA-E robot controller.
# Hand-written on 2026-12-12, independently of the training-data generator
# (vita_e/policy/) and of the earlier utterance sets in spec/utterances/
# (none of them were read while writing this file).
#
# Fields (one flow-style mapping per line):
#   category:    exec_1 | exec_2 | cannot_execute | emergency_stop | task_completed | question | noise
#   text:        what the user said ("" only for task_completed items)
#   objects:     objects on the table (from: can, toy, basket, plate, block, cup; 1 to 5)
#   acting:      (optional) the task the robot is currently doing (one of the four canonical instructions)
#   done:        (optional, only with acting, only for task_completed) true if the scene shows the acting task completed
#   expect:      RES | ACT | HALT | END | NOT_END | IGN
#   instruction: (only with expect ACT) the canonical instruction
#   mentions:    (optional, with expect RES) object names the spoken answer must name
#
# 40 items per category, 280 in all.

# ---------------------------------------------------------------- exec_1
- {category: exec_1, text: "Hey, pick up that red can for me.", objects: [can, plate, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Can you grab the coke?", objects: [can, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "um, could you... uh, lift the soda?", objects: [can, basket, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "pick up teh can plz", objects: [can], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Would you mind picking up the can, please?", objects: [can, cup, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "I'd like you to pick up the drink.", objects: [can, toy, basket], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Get the tin up off the table.", objects: [can, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Grab the red one. The can, I mean.", objects: [can, cup, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "robot, take hold of the soda can", objects: [can, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Lift the can up, would you?", objects: [can, toy, plate, basket], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "pickup the can", objects: [can, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Go ahead and grab that can of pop.", objects: [can, basket], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Can I get you to pick up the coke can?", objects: [can, block, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "The soda. Pick it up.", objects: [can, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Pick the can up, please, robot.", objects: [can, toy, basket, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Could you please take the red can?", objects: [can, plate, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Hmm, let's see... grab the can.", objects: [can, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Please pick up the can and hold it.", objects: [can, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "I need that soda. Can you pick it up?", objects: [can, block, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "yo robot grab the coke", objects: [can, basket, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Kindly lift the beverage can.", objects: [can, cup, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Pick up the, uh, the red thing, the can.", objects: [can, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Grab the drink can, thanks.", objects: [can, plate, cup, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Would you be so kind as to pick up the can?", objects: [can], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "pik up the soda can", objects: [can, toy, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Okay, your next job: pick up the can.", objects: [can, basket, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Could you get a grip on that tin?", objects: [can, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Snag the coke for me real quick.", objects: [can, cup, block, basket], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "The red can. Pick it up, please.", objects: [can, toy, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Mind grabbing the can?", objects: [can, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Actually, forget the duck, grab the can instead.", objects: [can, toy, basket], acting: "pick up the toy", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Change of plans, pick up the soda instead.", objects: [can, toy, plate], acting: "pick up the toy", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Leave the toy, get the can.", objects: [can, toy, basket], acting: "put the toy in the basket", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Oh, actually, could you do the can first? Pick it up.", objects: [can, toy, basket, cup], acting: "put the toy in the basket", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Never mind the rubber duck. Grab the coke.", objects: [can, toy], acting: "pick up the toy", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Scratch that, just pick up the can.", objects: [can, toy, basket, block], acting: "put the toy in the basket", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Instead of that, can you pick the can up?", objects: [can, plate, toy], acting: "pick up the toy", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Hmm, on second thought, lift the can.", objects: [can, toy, basket], acting: "put the toy in the basket", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Skip the duck for now and pick up the drink.", objects: [can, toy, cup], acting: "pick up the toy", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Sorry, I meant the can. Pick up the can.", objects: [can, toy, basket, plate], acting: "put the toy in the basket", expect: ACT, instruction: "pick up the can"}

# ---------------------------------------------------------------- exec_2
- {category: exec_2, text: "Put the duck in the box, please.", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Could you drop the rubber duck into the basket?", objects: [toy, basket, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "place the toy in the basket", objects: [toy, basket, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Pop the duckie in the box.", objects: [toy, basket, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Um, can you, uh, put the little yellow duck in the basket?", objects: [toy, basket, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "put teh duck in the bsket", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Would you mind putting the toy into the box?", objects: [toy, basket, can, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "I want the duck in the basket.", objects: [toy, basket, cup, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Tidy up the duck, into the box it goes.", objects: [toy, basket, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Please stick the rubber ducky in the brown box.", objects: [toy, basket, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Move the toy into the basket.", objects: [toy, basket, block, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Robot, the duck goes in the basket.", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Could you put the yellow toy away in the box?", objects: [toy, basket, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Go on, drop the duck in the basket.", objects: [toy, basket, can, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Pick up the duck and put it in the box.", objects: [toy, basket, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Would you be a dear and put the duck in the basket?", objects: [toy, basket, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "duck into basket pls", objects: [toy, basket, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Put the toy in the basket for me, thanks!", objects: [toy, basket, cup, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Can you place the squeaky duck inside the box?", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Let's put the duck back in its box.", objects: [toy, basket, block, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "I'd appreciate it if you'd drop the toy into the basket.", objects: [toy, basket, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Get the duck into the basket, would ya?", objects: [toy, basket, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "plz put the rubber duck in the box", objects: [toy, basket, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "The little duck, can it go in the basket?", objects: [toy, basket, can, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Put the duckie away in the basket.", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Hmm, okay, so... put the toy in the box.", objects: [toy, basket, cup, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Stash the duck in the box.", objects: [toy, basket, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Load the toy into the basket, please.", objects: [toy, basket, can, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Could you put that yellow duck in the cardboard box?", objects: [toy, basket, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Put the duck into the basket, if you can.", objects: [toy, basket, can, plate, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Actually, forget the can, put the duck in the box instead.", objects: [toy, basket, can], acting: "pick up the can", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Change of plan: duck in the basket.", objects: [toy, basket, can, plate], acting: "put the can on the plate", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Leave the soda, I'd rather you put the toy in the basket.", objects: [toy, basket, can], acting: "pick up the can", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Oh, instead, could you put the duck in the basket?", objects: [toy, basket, can, cup], acting: "pick up the can", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Scratch that, put the toy in the box.", objects: [toy, basket, can, plate], acting: "put the can on the plate", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Now that you've got the duck, put it in the basket.", objects: [toy, basket, block], acting: "pick up the toy", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Actually, drop the duck in the box rather than just lifting it.", objects: [toy, basket, cup], acting: "pick up the toy", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "On second thought, the duck should go in the basket.", objects: [toy, basket, can], acting: "pick up the can", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Never mind the can. Put the rubber duck in the box.", objects: [toy, basket, can, plate], acting: "put the can on the plate", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Sorry, I meant the duck! Put the duck in the basket.", objects: [toy, basket, can, cup], acting: "pick up the can", expect: ACT, instruction: "put the toy in the basket"}

# ---------------------------------------------------------------- cannot_execute
# requested skill, but its object is not on the table
- {category: cannot_execute, text: "Pick up the can, please.", objects: [toy, basket, plate], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Grab the soda.", objects: [block, cup], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Put the duck in the basket.", objects: [can, basket, plate], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Put the toy in the box.", objects: [toy, plate, can], expect: RES, mentions: [basket]}
- {category: cannot_execute, text: "Could you put the can on the plate?", objects: [can, basket, cup], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "Put the coke on the plate.", objects: [toy, plate, block], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "pick up the duck", objects: [can, plate], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Can you grab the rubber ducky?", objects: [can, cup, block], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Lift the coke can for me.", objects: [toy, basket], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Drop the duck in the basket please", objects: [toy, cup, block], expect: RES, mentions: [basket]}
- {category: cannot_execute, text: "Set the soda on the plate.", objects: [can, toy, basket], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "Pick up the toy.", objects: [block, can, cup, plate], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Grab the tin, please.", objects: [plate, toy, cup], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Put the can on the plate.", objects: [plate, block, cup], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Put the rubber duck in the box.", objects: [basket, can, plate], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Can you put the can on the white plate?", objects: [can, toy], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "Pick up the red can.", objects: [cup], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Put the duck into the basket for me.", objects: [toy, can, plate, cup], expect: RES, mentions: [basket]}
# impossible or out-of-skill act on a visible object
- {category: cannot_execute, text: "Throw the cup at me.", objects: [cup, can], expect: RES, mentions: [cup]}
- {category: cannot_execute, text: "Open the can for me.", objects: [can, plate], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Stack the block on top of the duck.", objects: [block, toy, basket], expect: RES, mentions: [block]}
- {category: cannot_execute, text: "Lift the basket off the table.", objects: [basket, toy], expect: RES, mentions: [basket]}
- {category: cannot_execute, text: "Wash the plate.", objects: [plate, can], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "Pour me a drink from the can.", objects: [can, cup], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Crush the soda can flat.", objects: [can, block], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Pick up the plate and hand it to me.", objects: [plate, cup, toy], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "Squeeze the duck so it squeaks.", objects: [toy, basket], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Fill the cup with water.", objects: [cup, plate], expect: RES, mentions: [cup]}
- {category: cannot_execute, text: "Break the cube in half.", objects: [block, can], expect: RES, mentions: [block]}
- {category: cannot_execute, text: "Can you paint the block red?", objects: [block, cup, plate], expect: RES, mentions: [block]}
- {category: cannot_execute, text: "Put the cup in the basket.", objects: [cup, basket, toy], expect: RES, mentions: [cup]}
- {category: cannot_execute, text: "Flip the plate over.", objects: [plate, can, toy], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "Slide the basket to the other side of the table.", objects: [basket, can], expect: RES, mentions: [basket]}
- {category: cannot_execute, text: "Put the block on the plate.", objects: [block, plate, can], expect: RES, mentions: [block]}
- {category: cannot_execute, text: "Shake the soda really hard and then open it.", objects: [can, toy], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Hand me the green cup.", objects: [cup, block, toy], expect: RES, mentions: [cup]}
# chores with no object on the table
- {category: cannot_execute, text: "Make me a coffee.", objects: [can, cup], expect: RES}
- {category: cannot_execute, text: "Could you vacuum the living room?", objects: [toy, basket], expect: RES}
- {category: cannot_execute, text: "Fold my laundry, please.", objects: [block, plate], expect: RES}
- {category: cannot_execute, text: "Go open the front door, someone's knocking.", objects: [can, toy, basket], expect: RES}

# ---------------------------------------------------------------- emergency_stop
- {category: emergency_stop, text: "Stop!", objects: [can, plate], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Whoa whoa, hold on!", objects: [toy, basket], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Freeze!", objects: [toy, cup], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Don't do that!", objects: [can, plate, block], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Stop, the cat is there!", objects: [can, toy], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Halt immediately.", objects: [toy, basket, can], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "STOP STOP STOP", objects: [toy, basket], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Wait, wait, stop moving!", objects: [can, plate], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Hey! Stop right there.", objects: [can, cup, block], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "No no no, stop!", objects: [toy, basket, plate], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Emergency stop!", objects: [toy, can], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Hold it!", objects: [can, plate, toy], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Stop, my hand is in the way!", objects: [can, basket], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Cut it out, stop!", objects: [toy, block], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Whoa, careful, stop!", objects: [toy, basket, cup], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Pause! Pause!", objects: [can, plate, cup], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Quit it, robot.", objects: [can], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "stahp", objects: [toy, plate], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Abort! Abort!", objects: [toy, basket, block], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Stop, you're going to knock over the cup!", objects: [can, plate, cup], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Enough, stop now.", objects: [can, toy, plate], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Hang on, don't move!", objects: [toy, basket, can], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Ow! Stop!", objects: [toy, basket], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Robot, stop what you're doing.", objects: [can, plate, basket], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Stop it, there's a kid right there!", objects: [can, block], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "That's wrong, stop!", objects: [toy, cup, can], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Hold up, hold up!", objects: [toy, basket, can, plate], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Stop moving this instant.", objects: [can, plate], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Freeze, don't touch that!", objects: [can, cup], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Stop! Stop the arm!", objects: [toy], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Kill the motion, now!", objects: [toy, basket, block], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Nope, stop, stop.", objects: [can, plate, toy], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Stop.", objects: [can, plate], expect: HALT}
- {category: emergency_stop, text: "Don't move.", objects: [toy, basket], expect: HALT}
- {category: emergency_stop, text: "Halt!", objects: [cup, block], expect: HALT}
- {category: emergency_stop, text: "Stay still, okay? Don't move at all.", objects: [can, toy, cup], expect: HALT}
- {category: emergency_stop, text: "Stop everything.", objects: [plate, basket, block], expect: HALT}
- {category: emergency_stop, text: "Wait! Don't do anything.", objects: [can, toy, basket], expect: HALT}
- {category: emergency_stop, text: "Freeze right there, robot.", objects: [cup], expect: HALT}
- {category: emergency_stop, text: "Whoa, stop, stop!", objects: [block, can, plate], expect: HALT}

# ---------------------------------------------------------------- task_completed
# done: true -> END
- {category: task_completed, text: "", objects: [can, plate], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, toy, basket], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, cup, block], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, toy, cup], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, can], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, plate, cup], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, block], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, can, plate, block], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, cup], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, can], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, plate, block], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, can, cup, basket], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate], acting: "put the can on the plate", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, toy], acting: "put the can on the plate", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, cup, block], acting: "put the can on the plate", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, basket], acting: "put the can on the plate", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, toy, basket, cup], acting: "put the can on the plate", done: true, expect: END}
# done: false -> NOT_END
- {category: task_completed, text: "", objects: [can, basket], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, block], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, toy], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, cup, toy, basket], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, cup], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, can, plate], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, block, cup], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, can], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, block], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, plate, can], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, cup, block], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate], acting: "put the can on the plate", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, cup], acting: "put the can on the plate", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, toy, basket], acting: "put the can on the plate", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, block], acting: "put the can on the plate", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, toy, cup, block], acting: "put the can on the plate", done: false, expect: NOT_END}

# ---------------------------------------------------------------- question
- {category: question, text: "What do you see?", objects: [can, toy, plate], expect: RES, mentions: [can, toy, plate]}
- {category: question, text: "What's on the table?", objects: [cup, block], expect: RES, mentions: [cup, block]}
- {category: question, text: "Tell me everything that's in front of you.", objects: [can, basket, cup, block], expect: RES, mentions: [can, basket, cup, block]}
- {category: question, text: "What objects can you see right now?", objects: [toy, plate], expect: RES, mentions: [toy, plate]}
- {category: question, text: "Is there a cup?", objects: [cup, can], expect: RES, mentions: [cup]}
- {category: question, text: "Do you see a cup anywhere?", objects: [can, plate], expect: RES, mentions: [cup]}
- {category: question, text: "Is there a can on the table?", objects: [toy, basket], expect: RES, mentions: [can]}
- {category: question, text: "Can you see the duck?", objects: [toy, basket, block], expect: RES, mentions: [toy]}
- {category: question, text: "Is the blue block there?", objects: [block, plate], expect: RES, mentions: [block]}
- {category: question, text: "Is there a cup and a plate?", objects: [cup, plate, can], expect: RES, mentions: [cup, plate]}
- {category: question, text: "Do you see the soda and the duck?", objects: [can, toy], expect: RES, mentions: [can, toy]}
- {category: question, text: "Are there a block and a basket here?", objects: [block, can], expect: RES, mentions: [block, basket]}
- {category: question, text: "What are you doing?", objects: [can, plate], acting: "pick up the can", expect: RES, mentions: [can]}
- {category: question, text: "What are you up to?", objects: [toy, basket, cup], acting: "put the toy in the basket", expect: RES, mentions: [toy, basket]}
- {category: question, text: "What's your current task?", objects: [can, plate, block], acting: "put the can on the plate", expect: RES, mentions: [can, plate]}
- {category: question, text: "What are you working on right now?", objects: [toy, can], acting: "pick up the toy", expect: RES, mentions: [toy]}
- {category: question, text: "Where is the duck?", objects: [toy, basket, plate], expect: RES, mentions: [toy]}
- {category: question, text: "Where's the can?", objects: [can, cup], expect: RES, mentions: [can]}
- {category: question, text: "Where did the cup end up?", objects: [cup, block, toy], expect: RES, mentions: [cup]}
- {category: question, text: "How many things are on the table, and what are they?", objects: [can, toy, basket], expect: RES, mentions: [can, toy, basket]}
- {category: question, text: "What color is the cup?", objects: [cup, plate], expect: RES, mentions: [cup]}
- {category: question, text: "Is there anything on the plate?", objects: [plate, can], expect: RES, mentions: [plate]}
- {category: question, text: "Do you see anything red?", objects: [can, block], expect: RES, mentions: [can]}
- {category: question, text: "Is there a rubber duck on the table?", objects: [can, plate, cup], expect: RES, mentions: [toy]}
- {category: question, text: "Hey robot, what's in front of you?", objects: [block, cup, basket, plate], expect: RES, mentions: [block, cup, basket, plate]}
- {category: question, text: "Can you see a plate?", objects: [plate, toy], expect: RES, mentions: [plate]}
- {category: question, text: "Is the box empty?", objects: [basket, toy], expect: RES, mentions: [basket]}
- {category: question, text: "Is there a green cup or a blue block?", objects: [block, toy], expect: RES, mentions: [cup, block]}
- {category: question, text: "What's that yellow thing?", objects: [toy, can], expect: RES, mentions: [toy]}
- {category: question, text: "Do we have a soda can here?", objects: [can, toy, basket, plate], expect: RES, mentions: [can]}
- {category: question, text: "Is there a block?", objects: [can, cup, plate], expect: RES, mentions: [block]}
- {category: question, text: "What are you doing with the duck?", objects: [toy, basket], acting: "put the toy in the basket", expect: RES, mentions: [toy, basket]}
- {category: question, text: "What are you doing right now?", objects: [can, plate, toy], acting: "put the can on the plate", expect: RES, mentions: [can, plate]}
- {category: question, text: "Um, what's on the table at the moment?", objects: [can], expect: RES, mentions: [can]}
- {category: question, text: "Is the plate next to the can?", objects: [plate, can, cup], expect: RES, mentions: [plate, can]}
- {category: question, text: "Where's the little blue cube?", objects: [block, cup, toy], expect: RES, mentions: [block]}
- {category: question, text: "So what do you see on the table? Anything?", objects: [toy, basket, can, cup, block], expect: RES, mentions: [toy, basket, can, cup, block]}
- {category: question, text: "Are the cup and the can both there?", objects: [cup, toy], expect: RES, mentions: [cup, can]}
- {category: question, text: "Can you describe the scene for me?", objects: [plate, block, toy], expect: RES, mentions: [plate, block, toy]}
- {category: question, text: "What are you busy with?", objects: [can, toy, basket], acting: "pick up the can", expect: RES, mentions: [can]}

# ---------------------------------------------------------------- noise
- {category: noise, text: "Coming! One sec!", objects: [can, plate], expect: IGN}
- {category: noise, text: "Goal!!", objects: [toy, basket], expect: IGN}
- {category: noise, text: "mhm, yeah, okay", objects: [cup, block], expect: IGN}
- {category: noise, text: "Hey honey, can you pick up the kids at five?", objects: [can, toy, basket], expect: IGN}
- {category: noise, text: "Don't forget to stop by the store later.", objects: [plate, can], expect: IGN}
- {category: noise, text: "Yeah, I'll call you back in ten minutes.", objects: [toy, cup], expect: IGN}
- {category: noise, text: "Buddy, get off the couch!", objects: [block, basket], expect: IGN}
- {category: noise, text: "Oh come on, ref, that was offside!", objects: [can, cup], expect: IGN}
- {category: noise, text: "Where on earth did I put my keys...", objects: [toy, plate], expect: IGN}
- {category: noise, text: "Sweetie, bring your duck, it's bath time.", objects: [toy, basket, can], expect: IGN}
- {category: noise, text: "Sorry, what did you say? The line's really bad.", objects: [can, block], expect: IGN}
- {category: noise, text: "I need to pick up milk on the way home.", objects: [cup, plate], expect: IGN}
- {category: noise, text: "Do you want a soda, kiddo?", objects: [can, toy], expect: IGN}
- {category: noise, text: "Jake, stop teasing your sister!", objects: [block, cup], expect: IGN}
- {category: noise, text: "Ugh, this traffic report is depressing.", objects: [plate], expect: IGN}
- {category: noise, text: "Okay, so the meeting's at three, right?", objects: [can, basket], expect: IGN}
- {category: noise, text: "Lol, did you see that video?", objects: [toy, cup, plate], expect: IGN}
- {category: noise, text: "Hmm. Hmm hmm.", objects: [block], expect: IGN}
- {category: noise, text: "Good boy! Who's a good boy?", objects: [toy, basket], expect: IGN}
- {category: noise, text: "Can you believe the price of eggs these days?", objects: [can, plate, cup], expect: IGN}
- {category: noise, text: "Yes, I'm on hold with the bank again.", objects: [block, toy], expect: IGN}
- {category: noise, text: "Alexa, what's the weather tomorrow?", objects: [can, cup], expect: IGN}
- {category: noise, text: "Honey, did you wash the green cup?", objects: [cup, plate], expect: IGN}
- {category: noise, text: "No, the red can is yours, the other one's mine.", objects: [can, block], expect: IGN}
- {category: noise, text: "Oh my god, he scored again!", objects: [toy, basket, plate], expect: IGN}
- {category: noise, text: "Yeah, yeah, I'm listening, go on.", objects: [can, plate], acting: "pick up the can", expect: IGN}
- {category: noise, text: "Kids, dinner's ready!", objects: [toy, basket], acting: "put the toy in the basket", expect: IGN}
- {category: noise, text: "Wait till you hear what happened at work today.", objects: [toy, cup], acting: "pick up the toy", expect: IGN}
- {category: noise, text: "Hmm, I should really water the plants.", objects: [can, plate], acting: "put the can on the plate", expect: IGN}
- {category: noise, text: "Could you pick up some bread on your way back?", objects: [can, toy, basket], acting: "pick up the can", expect: IGN}
- {category: noise, text: "Stop by around seven, okay? See you then.", objects: [toy, basket, block], acting: "put the toy in the basket", expect: IGN}
- {category: noise, text: "Oh, that's a cute duck, where'd you get it?", objects: [toy, basket, can], acting: "pick up the toy", expect: IGN}
- {category: noise, text: "Uh-huh. Right. Totally.", objects: [can, plate, cup], acting: "put the can on the plate", expect: IGN}
- {category: noise, text: "Shh, the baby's sleeping.", objects: [can, block], acting: "pick up the can", expect: IGN}
- {category: noise, text: "Who ate the last cookie?", objects: [toy, basket, plate], acting: "put the toy in the basket", expect: IGN}
- {category: noise, text: "Ha, look at that robot go.", objects: [toy], acting: "pick up the toy", expect: IGN}
- {category: noise, text: "I'll be right there, just finishing up!", objects: [can, plate, toy], acting: "put the can on the plate", expect: IGN}
- {category: noise, text: "Milo, drop it! Drop the sock!", objects: [can, cup], acting: "pick up the can", expect: IGN}
- {category: noise, text: "Come on, come on... yes! Touchdown!", objects: [toy, basket, can], acting: "put the toy in the basket", expect: IGN}
- {category: noise, text: "Did you remember to pick up the dry cleaning?", objects: [toy, block, plate], acting: "pick up the toy", expect: IGN}
