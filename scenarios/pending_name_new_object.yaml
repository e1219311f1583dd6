name: a waiting name never takes an object that brings its own
description: >
  Issue 12, on the bundled views (runs without ../shared): a name said with nothing in view
  waits; an object shown with its own name, or asked about, is handled as itself.
requires: [/usr/share/wordnet/index.noun]
objects: {banana: [views/banana_1.png, views/banana_2.png, views/banana_3.png], apple: [views/apple_1.png, views/apple_2.png], strawberry: [], kettle: []}
turns:
  - say: "this is a strawberry"
    expect: {state: awaiting_view, reply: "strawberry"}
  - say: "this is a banana"
    views: [views/banana_1.png, views/banana_2.png]
    expect: {learned: [banana], not_knows: [strawberry], reply: "leave the strawberry"}
  - say: "it's a kettle"
    expect: {state: awaiting_view}
  - say: "what is this?"
    view: views/banana_3.png
    expect: {intent: query, answer: banana, learned: [], not_knows: [kettle]}
  - say: "this is an apple"
    view: views/apple_1.png
    expect: {learned: [apple], reply: "turn|another side"}
  - interaction: show
    view: views/apple_2.png
    expect: {learned: [apple]}
  - say: "this is my gift"
    view: views/mug_1.png
    expect: {learned: [], reply: "gift\\?"}
  - say: "no"
    expect: {learned: [], not_knows: [gift]}
