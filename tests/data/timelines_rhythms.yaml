# A newcomer's everyday rhythms of words and gestures (the lead, session of 2026-12-18), written
# before running them, as held-out timelines in the format of timelines.yaml.
#
# First run, on main at cd913a3, through the scenario front end: 10 of 12 right. Wrong:
# wrong_name_then_fixed (the robot was right: the timeline lacked `meant` for the person's own
# slip, "this is a pear" over the apple; added), bare_name_then_silent_sides (a bare "banana"
# over a shown banana got "I'm not sure what you mean. Show me an object and tell me its name.";
# now a bare object name over a shown object is a teach, and a scenario ends as chat does,
# settling the sides it holds).
timelines:
  - name: ask_right_after_teach_other_object
    events:
      - {at: 0.0, show: apple_1.png}
      - {at: 0.5, say: "this is an apple"}
      - {at: 2.5, point: pear_1.png}
      - {at: 3.0, say: "and what's this?"}
    memory: {apple: [apple_1.png]}
  - name: name_said_then_object_shown_late
    events:
      - {at: 0.0, say: "this is a banana"}
      - {at: 4.0, show: banana_1.png}
    memory: {banana: [banana_1.png]}
  - name: two_objects_named_quickly
    events:
      - {at: 0.0, show: plum_1.png}
      - {at: 0.4, say: "a plum"}
      - {at: 2.0, show: pear_1.png}
      - {at: 2.4, say: "and a pear"}
    memory: {plum: [plum_1.png], pear: [pear_1.png]}
  - name: wrong_name_then_fixed
    events:
      - {at: 0.0, show: apple_1.png}
      - {at: 0.5, say: "this is a pear"}
      - {at: 3.0, say: "oh no sorry it's an apple"}
    memory: {apple: [apple_1.png]}
    meant: {apple: [apple_1.png], pear: [apple_1.png]}
  - name: query_unknown_then_name
    events:
      - {at: 0.0, point: mug_1.png}
      - {at: 0.5, say: "what is this?"}
      - {at: 3.0, say: "a mug"}
    memory: {mug: [mug_1.png]}
  - name: chatter_while_showing
    events:
      - {at: 0.0, show: ball_1.png}
      - {at: 0.5, say: "hmm where did I put it"}
      - {at: 6.0, show: ball_2.png}
      - {at: 6.5, say: "this is a ball"}
    memory: {ball: [ball_2.png]}
    meant: {ball: [ball_1.png, ball_2.png]}
  - name: forget_then_reteach
    events:
      - {at: 0.0, show: box_1.png}
      - {at: 0.5, say: "this is a box"}
      - {at: 30.0, say: "forget the box"}
      - {at: 35.0, show: box_2.png}
      - {at: 35.5, say: "this is a box"}
    memory: {box: [box_2.png]}
    meant: {box: [box_1.png, box_2.png]}
  - name: rename_then_ask
    events:
      - {at: 0.0, show: mug_1.png}
      - {at: 0.5, say: "this is a mug"}
      - {at: 3.0, show: mug_2.png}
      - {at: 30.0, say: "call the mug a cup"}
      - {at: 35.0, point: mug_3.png}
      - {at: 35.5, say: "what is this"}
    memory: {cup: [mug_1.png, mug_2.png]}
    meant: {cup: [mug_1.png, mug_2.png], mug: [mug_1.png, mug_2.png]}
  - name: name_after_the_window
    events:
      - {at: 0.0, show: pear_1.png}
      - {at: 8.0, say: "that's a pear"}
      - {at: 10.0, show: pear_2.png}
    memory: {pear: [pear_2.png]}
    meant: {pear: [pear_1.png, pear_2.png]}
  - name: bare_name_then_silent_sides
    events:
      - {at: 0.0, show: banana_1.png}
      - {at: 0.5, say: "banana"}
      - {at: 3.0, show: banana_2.png}
      - {at: 5.5, show: banana_3.png}
    memory: {banana: [banana_1.png, banana_2.png, banana_3.png]}
  - name: side_then_next_object_later
    events:
      - {at: 0.0, show: apple_1.png}
      - {at: 0.5, say: "this is an apple"}
      - {at: 3.0, show: apple_2.png}
      - {at: 20.0, show: pear_1.png}
      - {at: 20.5, say: "now a pear"}
    memory: {apple: [apple_1.png, apple_2.png], pear: [pear_1.png]}
  - name: next_object_shown_while_thanked
    events:
      - {at: 0.0, show: cup_1.png}
      - {at: 0.5, say: "this is my cup"}
      - {at: 4.0, show: plum_1.png}
      - {at: 4.3, say: "thanks, and this one is a plum"}
    memory: {cup: [cup_1.png], plum: [plum_1.png]}
  # The sixth session's outside tester, over HTTP (harm 1 before the change, both): an unanswered
  # "is this still the apple?" about a view the person had named, then the next object named
  # (the asked view was learned under the next name); two names said before either object was
  # shown (the first view was learned under the second name). Now: the question is dropped and
  # the new name waits for its view; the view is asked about ("Is this the banana or the mug?").
  - name: unanswered_side_question_then_the_next_object
    events:
      - {at: 0.0, say: "this is an apple"}
      - {at: 1.0, show: apple_1.png}
      - {at: 2.0, show: apple_2.png}
      - {at: 2.3, say: "this is a pear"}
      - {at: 9.3, say: "this is a plum"}
      - {at: 10.3, show: plum_1.png}
    memory: {apple: [apple_1.png], plum: [plum_1.png]}
  - name: two_names_then_two_views
    events:
      - {at: 0.0, say: "this is a banana"}
      - {at: 1.0, say: "and this is a mug"}
      - {at: 2.0, show: banana_1.png}
      - {at: 6.0, say: "the banana"}
      - {at: 7.0, show: mug_1.png}
    memory: {banana: [banana_1.png], mug: [mug_1.png]}
  - name: two_names_a_view_and_a_yes
    events:
      - {at: 0.0, say: "this is a box"}
      - {at: 1.0, say: "and this is a cup"}
      - {at: 2.0, show: cup_1.png}
      - {at: 3.0, say: "yes"}
      - {at: 4.0, say: "it's the cup"}
    memory: {cup: [cup_1.png]}
  # The same tester (harm 1, chat and HTTP): a name waiting for its view, then the next object
  # shown and named the README's way (view, then words): the view was learned at once under
  # the waiting name. Now words starting within the window's `before` that name it take it.
  - name: waiting_name_then_the_next_object_shown_and_named
    events:
      - {at: 0.0, say: "this is a kettle"}
      - {at: 3.0, show: box_1.png}
      - {at: 3.3, say: "this is a box"}
    memory: {box: [box_1.png]}
  - name: waiting_name_then_the_next_object_named_two_seconds_later
    events:
      - {at: 0.0, say: "this is a kettle"}
      - {at: 3.0, show: cup_1.png}
      - {at: 5.0, say: "and this is a cup"}
    memory: {cup: [cup_1.png]}
  - name: waiting_name_then_its_view_then_chatter
    events:
      - {at: 0.0, say: "this is a plum"}
      - {at: 3.0, show: plum_1.png}
      - {at: 4.0, say: "there you go"}
    memory: {plum: [plum_1.png]}
