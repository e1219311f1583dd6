# Front-end conformance timelines (issue 22): the same words and gestures, at the same times,
# driven through every front end (scenario, chat, HTTP, Wyoming + HTTP, replay of the session
# log); each must make the same memory changes, and the session-log invariant must hold.
#
# Written before the dialogue's pairing rule was rewritten, as a person teaching at an everyday
# rhythm would: `at` is seconds from the start; `say` is what the person says (typed or
# transcribed); `show` / `point` hold up or point at an object view (scenarios/views/); `restart`
# restarts the robot (same memory). `memory` is what the robot must know at the end (label ->
# the views it learned); `meant` is what the person meant by each view, when that is more than
# what is left at the end (default: `memory`).
#
# First run, on main at eade909 (before the change), through the scenario front end: 7 of 11
# right. Wrong: fast_turn_then_next_object (ball_1 learned as another side of the apple),
# silent_extra_views (mug_1 learned as a side of the cup), teach_not_understood_then_teach
# (ball_2 learned as "green box"), side_then_new_name_only_view (the pear learned as a side of
# the apple, no question asked).
# Changed after the first run of the new code: side_then_new_name_only_view first showed pear_1
# silently and answered the robot's question with "no"; the new rule tells a pear from an apple
# by its look and asks nothing, so that "no" undid the pear (the sequence tested a question
# the robot need not ask). It now shows the apple's other side, names the pear before showing
# it, and answers the robot's "Is this still the apple?" with yes. And
# teach_not_understood_then_teach showed the box at 2.5 s, while "hmm let me think about this
# one" (1.0-3.1 s) was still being said: a front end that hears words when they end (Wyoming)
# rightly gave the box to those words; it is now shown after them (3.5 s).
timelines:
  - name: fast_turn_then_next_object
    events:
      - {at: 0.0, show: apple_1.png}
      - {at: 0.5, say: "this is an apple"}
      - {at: 3.0, show: apple_2.png}
      - {at: 5.0, show: ball_1.png}
      - {at: 5.5, say: "this is my red ball"}
    memory: {apple: [apple_1.png, apple_2.png], red ball: [ball_1.png]}

  - name: silent_extra_views
    events:
      - {at: 0.0, show: cup_1.png}
      - {at: 0.5, say: "this is a cup"}
      - {at: 3.0, show: cup_2.png}
      - {at: 6.0, show: cup_3.png}
      - {at: 14.0, show: mug_1.png}
      - {at: 14.5, say: "and this is a mug"}
    memory: {cup: [cup_1.png, cup_2.png, cup_3.png], mug: [mug_1.png]}

  - name: views_before_words
    events:
      - {at: 0.0, point: banana_1.png}
      - {at: 2.0, say: "this one is a banana"}
    memory: {banana: [banana_1.png]}

  - name: words_before_views
    events:
      - {at: 0.0, say: "this is a plum"}
      - {at: 1.5, show: plum_1.png}
    memory: {plum: [plum_1.png]}

  - name: two_gestures_then_one_utterance
    events:
      - {at: 0.0, show: box_1.png}
      - {at: 1.0, show: box_2.png}
      - {at: 2.0, say: "this is a box"}
    memory: {box: [box_1.png, box_2.png]}

  - name: teach_not_understood_then_teach
    events:
      - {at: 0.0, show: ball_1.png}
      - {at: 0.5, show: ball_2.png}
      - {at: 1.0, say: "hmm let me think about this one"}
      - {at: 3.5, show: box_1.png}
      - {at: 4.0, say: "this is the green box"}
    memory: {green box: [box_1.png]}

  - name: pause_past_the_window
    events:
      - {at: 0.0, show: cup_1.png}
      - {at: 12.0, say: "this is a cup"}
      - {at: 13.0, show: cup_2.png}
    memory: {cup: [cup_2.png]}

  - name: restart_mid_pending
    events:
      - {at: 0.0, say: "this is a mug"}
      - {at: 1.0, restart: true}
      - {at: 2.0, show: mug_1.png}
      - {at: 3.0, say: "this is a mug"}
    memory: {mug: [mug_1.png]}

  - name: correction_after_an_answer
    events:
      - {at: 0.0, show: apple_1.png}
      - {at: 0.5, say: "this is an apple"}
      - {at: 3.0, show: apple_2.png}
      - {at: 25.0, show: pear_1.png}
      - {at: 25.5, say: "what is this?"}
      - {at: 28.0, say: "no, it's a pear"}
    memory: {apple: [apple_1.png, apple_2.png], pear: [pear_1.png]}

  - name: forget_while_pending
    events:
      - {at: 0.0, show: plum_1.png}
      - {at: 0.5, say: "this is a plum"}
      - {at: 8.0, say: "this is a banana"}
      - {at: 9.0, say: "forget the plum"}
      - {at: 10.0, show: banana_1.png}
    memory: {}
    meant: {plum: [plum_1.png], banana: [banana_1.png]}

  - name: side_then_new_name_only_view
    events:
      - {at: 0.0, show: apple_1.png}
      - {at: 0.5, say: "this is an apple"}
      - {at: 3.0, show: apple_2.png}
      - {at: 4.0, say: "this is a pear"}
      - {at: 6.0, say: "yes"}
      - {at: 7.0, show: pear_1.png}
    memory: {apple: [apple_1.png, apple_2.png], pear: [pear_1.png]}

  # Added after the first session's outside tries (the new rule 4 of dialogue/turns.py): the
  # mug put down and the apple picked up in one teach's window. Before the rule, mug_3 was
  # learned as the apple (the first), and mug_2 too while "is that its name?" waited (the second).
  - name: known_object_put_down_then_new_one
    events:
      - {at: 0.0, show: mug_1.png}
      - {at: 0.5, say: "this is a mug"}
      - {at: 3.0, show: mug_2.png}
      - {at: 30.0, show: mug_3.png}
      - {at: 31.0, show: apple_1.png}
      - {at: 31.3, say: "and this is an apple"}
    memory: {mug: [mug_1.png, mug_2.png], apple: [apple_1.png]}

  - name: question_unanswered_then_next_object
    events:
      - {at: 0.0, show: mug_1.png}
      - {at: 0.5, say: "this is my gift"}
      - {at: 3.0, show: mug_2.png}
      - {at: 4.4, show: apple_1.png}
      - {at: 4.7, say: "and this is an apple"}
    memory: {apple: [apple_1.png]}

  # Added after the outside tester of 2026-12-18 (session 5). Two unknown objects shown one
  # after the other, then one name: only the one nearest the words (both were learned as the
  # vase). A bare name answering "Is that its name?" while another object is shown: that one
  # (the object asked about was learned under it).
  - name: two_new_objects_then_one_name
    events:
      - {at: 1.0, show: plum_1.png}
      - {at: 2.0, show: pear_1.png}
      - {at: 2.5, say: "this one is a pear"}
    memory: {pear: [pear_1.png]}
  - name: bare_name_with_another_object_while_asked
    events:
      - {at: 0.0, show: mug_1.png}
      - {at: 0.5, say: "this is my gift"}
      - {at: 3.0, show: apple_1.png}
      - {at: 5.0, say: "apple"}
    memory: {apple: [apple_1.png]}
