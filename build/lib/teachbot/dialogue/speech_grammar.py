"""The dialogue's own language as a speech grammar (JSGF), for the recogniser's second pass.

The hassil templates in ``grammar_en.yaml`` are already almost JSGF: ``(a|b)``, ``[optional]``,
``<rule>``; the ``{name}``/``{wrong}`` wildcards become a ``<name>`` rule whose alternatives are
given per utterance (the objects in memory plus word spans of the open-vocabulary first pass).
One source of truth: a template added for the parser is recognised by the second pass too.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable
from typing import Any

__all__ = ["bias_prompt", "carrier_words", "dialogue_jsgf", "name_candidates"]

_WORD = re.compile(r"(?<![<\w'])[a-z][a-z']*(?![>\w'])")


def _to_jsgf(template: str) -> str:
    text = template.replace("{name}", "<name>").replace("{wrong}", "<name>")
    text = re.sub(r"[?!.,;:\"]", " ", text.lower())
    for mark in "()[]|":
        text = text.replace(mark, f" {mark} ")
    return " ".join(text.split())


def _sentences(grammar: dict[str, Any]) -> list[str]:
    return [
        _to_jsgf(sentence)
        for intent in grammar["intents"].values()
        for block in intent["data"]
        for sentence in block["sentences"]
    ]


def carrier_words(grammar: dict[str, Any]) -> frozenset[str]:
    """Every word the templates, rules and openers use (the words around a name)."""
    texts = _sentences(grammar) + [str(v) for v in grammar.get("expansion_rules", {}).values()]
    texts += [str(o) for o in grammar.get("normalize", {}).get("openers", [])]
    return frozenset(w for t in texts for w in _WORD.findall(t.lower()))


def dialogue_jsgf(
    grammar: dict[str, Any], names: Iterable[str], in_dictionary: Callable[[str], bool]
) -> str:
    """A JSGF grammar accepting what the templates accept, with ``names`` in the name slot.

    Words the recogniser's dictionary lacks are spelled out from the grammar's contraction
    table when it has them ("dont" -> "do not") or dropped from their group of alternatives;
    a template that still has an unknown word is left out (JSGF's ``<VOID>`` would be the
    textbook way, but with it pocketsphinx 5 accepts nothing at all).
    """
    expansions = {
        str(k).lower(): str(v).lower()
        for k, v in grammar.get("normalize", {}).get("contractions", {}).items()
    }

    def spell(text: str) -> str | None:
        # A one-word alternative the dictionary lacks is dropped from its group:
        # "( forget | unlearn | delete )" -> "( forget | delete )".
        for word in set(_WORD.findall(text)):
            if not in_dictionary(word) and word not in expansions:
                text = re.sub(rf"\| {re.escape(word)} (?=[|)\]])", "", text)
                text = re.sub(rf"(?<=[(\[]) {re.escape(word)} \|", "", text)

        def fix(match: re.Match[str]) -> str:
            word = match.group(0)
            if in_dictionary(word):
                return word
            full = expansions.get(word)
            if full is not None and all(in_dictionary(w) for w in full.split()):
                return full
            raise KeyError(word)

        try:
            return _WORD.sub(fix, text)
        except KeyError:
            return None

    usable_names = sorted({n for n in names if n and all(in_dictionary(w) for w in n.split())})
    if not usable_names:
        raise ValueError("no name the recogniser's dictionary can spell")
    rules = {}
    for key, value in grammar.get("expansion_rules", {}).items():
        spelled = spell(_to_jsgf(str(value)))
        if spelled is None:
            raise ValueError(f"expansion rule <{key}> has a word the dictionary lacks")
        rules[key] = spelled
    sentences = [s for s in (spell(t) for t in _sentences(grammar)) if s]
    openers = [
        o for o in (spell(_to_jsgf(str(x))) for x in grammar["normalize"].get("openers", [])) if o
    ]
    lines = ["#JSGF V1.0;", "grammar teachbot;"]
    lines += [f"<{key}> = {value} ;" for key, value in rules.items()]
    lines.append("<name> = " + " | ".join(usable_names) + " ;")
    body = " | ".join(f"( {s} )" for s in sentences)
    if openers:
        lines.append("<opener> = " + " | ".join(openers) + " ;")
        lines.append(f"public <utterance> = [ <opener> ] ( {body} ) ;")
    else:
        lines.append(f"public <utterance> = ( {body} ) ;")
    return "\n".join(lines)


def name_candidates(
    hypothesis: str,
    carrier: frozenset[str],
    in_dictionary: Callable[[str], bool],
    known: Iterable[str] = (),
    max_words: int = 3,
) -> list[str]:
    """Names the second pass may choose from: the known ones, plus every span of up to
    ``max_words`` words of the first pass's text that neither starts nor ends with a carrier
    word.

    The first pass (open vocabulary) often hears the name right and the words around it
    wrong ("the issues a flower pot"); the grammar pass then fixes the words around it.
    """
    words = hypothesis.lower().split()
    out = {k.lower() for k in known if all(in_dictionary(w) for w in k.lower().split())}
    for n in range(1, max_words + 1):
        for i in range(len(words) - n + 1):
            span = words[i : i + n]
            # The grammar puts determiners and carrier words around the slot itself.
            if span[0] in carrier or span[-1] in carrier:
                continue
            if not all(in_dictionary(w) for w in span):
                continue
            out.add(" ".join(span))
    return sorted(out)


def _render_first(template: str, rules: dict[str, str], depth: int = 0) -> str:
    """A template's plainest sentence: no optional parts, the first alternative of each group,
    rules expanded, the name slot as "it"."""
    text = template.replace("{name}", "it").replace("{wrong}", "it")
    while True:
        stripped = re.sub(r"\[[^\[\]]*\]", "", text)
        stripped = re.sub(r"\(([^()|]*)(\|[^()]*)?\)", r"\1", stripped)
        if stripped == text:
            break
        text = stripped
    if depth < 3:
        text = re.sub(
            r"<(\w+)>", lambda m: _render_first(rules.get(m.group(1), ""), rules, depth + 1), text
        )
    return " ".join(re.sub(r"[{}<>|()\[\]]", " ", text).split())


def bias_prompt(grammar: dict[str, Any], known: Iterable[str] = (), max_names: int = 30) -> str:
    """Text to steer an open recogniser (Whisper's ``initial_prompt`` or ``hotwords``) toward
    the dialogue: one plain sentence per intent from the templates, then the known names.

    A prompt only shifts probabilities, so a name nobody taught yet still comes through."""
    rules = {str(k): str(v) for k, v in grammar.get("expansion_rules", {}).items()}
    sentences = []
    for intent in grammar["intents"].values():
        for block in intent["data"][:1]:
            for template in block["sentences"][:1]:
                sentence = _render_first(str(template), rules)
                if sentence:
                    sentences.append(sentence[0].upper() + sentence[1:] + ".")
    names = list(dict.fromkeys(k.strip().lower() for k in known if k.strip()))[:max_names]
    text = " ".join(sentences)
    if names:
        text += " Objects: " + ", ".join(names) + "."
    return text
