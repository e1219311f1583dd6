"""The runtime room: the Agent that composes the other rooms, and what runs it.

``core`` (:class:`~teachbot.agent.core.Agent`, ``TurnResult``, ``open_memory``), ``session`` (the
live
and replay loop, its sources and recorder), ``voice`` (spoken replies), ``config`` and
``paths`` (read once, checked at start-up), ``views`` (the one view describer), ``harness``
(scenario runner and demo) and ``cli`` (the ``teachbot`` command). It imports ``dialogue``,
``perception`` and ``memory``; they never import it. Embedders use ``import teachbot``
(docs/embedding.md); the layout is in docs/architecture.md.
"""
