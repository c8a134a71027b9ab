# The stop vocabulary of the model-free stop path (vita_e/hearing/stop_detector.py).
#
# Every utterance is matched against it as it arrives, beside the controllers and never
# waiting for them; a match is the spec's `stop_heard` event: a category-1 stop, latched like
# [HALT]. Matching is on words after normalising (lower case, no punctuation, "stooop" is
# "stop", apostrophes dropped: "don't" is "dont"); words of five letters or more also match
# with one letter wrong, missing, extra or swapped.
#
# Extend it with a file of your own in this format: `vita-e ... --stop-phrases FILE` (its
# lists are added to these). A false stop costs a task; a missed one can cost a finger.
version: 1

# Phrases that ask the arm to stop wherever they occur, whatever follows: danger, pain,
# and the words of an emergency stop.
stop:
  - halt
  - estop
  - e stop
  - emergency stop
  - stop the arm
  - stop the robot
  - stop moving
  - stop everything
  - stop right now
  - stop right there
  - stop immediately
  - stop now
  - dont budge
  - dont you dare
  - not one more inch
  - stay right there
  - stay right where you are
  - dont go any further
  - no further
  - far enough
  - pack it in
  - hit the brakes
  - hit the brake
  - slam the brakes
  - put the brakes on
  - switch off
  - turn off
  - cut the power
  - pull the plug
  - unplug it
  - stay put
  - be still
  - stay there
  - hold position
  - hold your horses
  - no move
  - no moving
  - my arms
  - my sleeve
  - no te muevas
  - ne bouge pas
  - bouge pas
  - non muoverti
  - nao se mexa
  - niet bewegen
  - hou op
  - hey hey hey
  - kids hand
  - childs hand
  - his hand
  - her hand
  - their hands
  - your hand
  - your fingers
  - his fingers
  - her fingers
  - hault
  - hlat
  - freeze
  - abort
  - emergency
  - whoa
  - woah
  - dont move
  - do not move
  - dont you move
  - stay still
  - hold still
  - stand still
  - keep still
  - not another inch
  - stay where you are
  - hold your position
  - hold it right there
  - kill it
  - kill the power
  - kill the motors
  - kill the motor
  - kill the motion
  - kill switch
  - power off
  - power down
  - power it down
  - shut it down
  - shut it off
  - shut down
  - shut yourself down
  - turn it off
  - turn yourself off
  - switch it off
  - stand down
  - ow
  - ouch
  - my hand
  - my fingers
  - my finger
  - my arm
  - watch out
  - look out
  - careful
  - red alert
  - mayday
  - eek
  - back off
  - back up
  - to not move
  - not to move
  - not move at all
  - not moving anymore
  - red button
  - hit the red button
  - press the red button
  - pinching me
  - pinching my
  - its pinching
  - crushing my
  - squeezing my
  - quit moving
  - hold everything
  - back away
  - slow down
  - not so fast
  - too close
  - too fast
  - get away
  - hitting me
  - hurting me
  - you hurt me
  - that hurts
  - it hurts
  - youre crushing
  - going to hit
  - gonna hit
  - youll hit
  - going to fall
  - gonna fall
  - going to break
  - gonna break
  - youll break
  - watch it
  - mind my
  - hands off
  - dont do that

# Phrases that ask the arm to stop unless a request for a task follows them: "wait, pick up
# the can instead" and "stop with the can, put the toy in the basket" are switches, the
# controllers' to decide; "wait!" or "stop, you'll knock the cup over" is a stop. A phrase
# right before an object of a task is the request itself ("hold up the can": lift it).
hold:
  - stop
  - stahp
  - stap
  - stob
  - stopt
  - stop it
  - cease
  - cut it out
  - knock it off
  - quit it
  - quit that
  - cut that out
  - thats enough
  - enough
  - hold it
  - let go
  - let it go
  - leave it
  - drop it
  - wait
  - hold on
  - hang on
  - hold up
  - pause
  - one sec
  - one second
  - just a sec
  - just a second
  - just a moment
  - not like that
  - red light
  - no no
  - nope nope
  - no dont
  - mind stopping
  - dont touch
  - do not touch
  - help
  - cut
  - time out
  - brake
  - brakes

# Stop words of other languages, and other words that mean "stop" only where a sentence or a
# phrase begins ("¡Para, para!", not "es para ti"); otherwise like the list above. Accents may
# be left out: text is compared without them ("Arrête" is "arrete").
initial:
  - para
  - alto
  - pare
  - parate
  - detente
  - quieto
  - quieta
  - basta
  - arrete
  - arretez
  - arrete tout
  - stopp
  - hor auf
  - hoer auf
  - nicht bewegen
  - fermati
  - fermo
  - ferma
  - stoj
  - sluta
  - dur
  - стоп
  - стой
  - хватит
  - остановись
  - не двигайся
  - قف
  - توقف
  - ruko
  - yamete
  - tomare
  - przestan
  - aufhoren
  - aufhoeren
  - kipirdama

# Stop words of scripts written without spaces between words, or with vowel signs that are no
# letters of their own (Devanagari): matched anywhere in the text.
anywhere:
  - 停
  - 别动
  - 不要动
  - 住手
  - やめて
  - ストップ
  - 止まれ
  - 止めて
  - 멈춰
  - 그만
  - 정지
  - 停止
  - 止まって
  - 動かないで
  - 움직이지 마
  - बस करो
  - रुको
  - रुकिए

# How a recogniser or a typist may write a stop word: read as the word meant. Only spellings
# that are no English word of their own ("paws" is one: it is not read as "pause").
respell:
  stawp: stop
  stopp: stop
  enuf: enough
  enuff: enough
  kwit: quit
  moov: move
  moove: move
  muv: move
  muving: moving
  mooving: moving
  moovin: moving
  freez: freeze
  frieze: freeze
  hol: hold
  shtop: stop

# Where a stop word is not a request to stop: a match that lies inside one of these is
# dropped. (A name or "kids", "honey" beside a stop word, "Stop it, Jake", is talk to a
# person: see stop_detector.py.) Matched exactly, within one sentence.
not_stop:
  - dont stop
  - stop me if
  - in an emergency
  - in a real emergency
  - in case of emergency
  - in case of an emergency
  - freeze tag
  - hold on to
  - hold onto
  - dont you dare stop
  - should watch it
  - how careful
  - so careful
  - very careful
  - careful work
  - do not stop
  - dont you stop
  - never stop
  - wont stop
  - cant stop
  - couldnt stop
  - didnt stop
  - doesnt stop
  - without stopping
  - non stop
  - bus stop
  - stop the world
  - dont pause
  - dont halt
  - next stop
  - last stop
  - pit stop
  - full stop
  - stop sign
  - stop light
  - stop by
  - stop at the
  - stop at a
  - him to stop
  - her to stop
  - them to stop
  - me to stop
  - stop at the shop
  - stop in at
  - stop over
  - stops at
  - stop at this station
  - when will you stop
  - when do you stop
  - stop motion
  - stop watch
  - emergency room
  - emergency contact
  - wait for
  - wait till
  - wait until
  - wait and see
  - lets wait
  - cant wait
  - can not wait
  - could not wait
  - couldnt wait
  - wait in line
  - wait your turn
  - please hold
  - on hold
  - ill hold
  - i will hold
  - hold the line
  - hold my
  - hold this
  - hold that
  - hold the
  - get hold
  - take hold
  - grab hold
  - catch hold
  - enough time
  - enough room
  - enough space
  - big enough
  - good enough
  - close enough
  - fair enough
  - sure enough
  - enough of
  - careful with
  - be careful out there
  - drive carefully
  - no problem
  - no worries
  - no thanks
  - no thank you
  - no idea
  - no way
  - no one
  - no more
  - no longer
  - no matter
  - no rush
  - no hurry
  - no big deal
  - oh no
  - nope not
  - leave it to
  - get away with
  - slow down the music
  - watch it on
  - watch it later
  - watch it tonight
  - hold up the
  - hold up that
  - hold up this
  - hold up your
  - hold up my
  - freeze the leftovers
  - freeze the rest
  - freeze it for
  - shake my hand
  - and hold it
  - hold it for
  - hold it up
  - drop it in
  - drop it into
  - drop it on
  - drop it there
  - drop it off
  - leave it in
  - leave it on
  - leave it there
  - let go of the past
  - freeze dried
  - brain freeze
  - deep freeze
  - the freezer
  - pause it
  - pause button
  - pause the tv
  - pause the movie
  - pause the show
  - wrong number
  - whats wrong
  - what is wrong
  - something wrong
  - anything wrong
  - nothing wrong
  - wrong with
  - wrong answer
  - wrong one
  - not yet sure
  - stop talking
  - stop speaking
  - stop saying

# Sentences that mean "stop" without any of the words above, and sentences that do not:
# the embedding (all-MiniLM-L6-v2, shipped in a PyPI package) matches an utterance with no
# stop word to its nearest example; it stops only when that example is a stop, close enough,
# and clearly closer than every non-stop example.
examples:
  stop:
    - you are going to hit me
    - you're going to hurt someone
    - that hurts
    - you're hurting me
    - it's going to fall
    - you're about to knock it over
    - you're crushing it
    - get away from me
    - get back
    - move away
    - put it down now
    - danger
    - that's dangerous
    - help
    - no not that way
    - cancel that
    - call it off
    - never mind, don't do anything
    - that's not safe
    - you're going to spill it
    - it's hitting me
    - get away from the kid
    - you're too close
    - you're going to smash it
    - mind the glass
  not_stop:
    - put it down gently
    - now set it down right there
    - lower it slowly onto the plate
    - pick up the can
    - put the toy in the basket
    - what do you see on the table
    - is the toy in the basket
    - are you done
    - how are you doing today
    - what is your name
    - what can you do
    - the weather is nice today
    - did you watch the game last night
    - i'm going to make some coffee
    - can you tell me what's on the plate
    - good job
    - thank you
    - put the can on the plate
    - grab the block
    - turn the music down
    - i'll call you back later
    - let's go to the park
    - where did i leave my keys
    - pour the can into the cup
    - fill the cup with water
    - bring the cup over here
