"""Utterances with nothing usable (plan ``[?]``): random sentences, small talk, "I don't know".

The random-sentence grammar plays the role of the paper's random sentence generator (§IV-A); its
lexicon avoids every word that could be read as a route step (left, right, turn, hall, …).
"""

from __future__ import annotations

import random
from typing import Final

from dialnav.data.dialogue.realize import Talk

__all__ = ["empty_utterance"]

_SUBJECTS: Final = (
    "the old man", "my cat", "the teacher", "a tall woman", "the neighbor's dog", "my brother",
    "the mayor", "a small child", "the chef", "our team", "the pilot", "my grandmother",
    "the new student", "a stranger", "the band", "the farmer", "my roommate", "the doctor",
    "the bus driver", "a squirrel", "the artist", "the committee", "her uncle", "the baker",
    "everyone at the party", "the kids", "a parrot", "the librarian", "my boss", "the author",
    "the plumber", "a young gardener", "my cousin", "the astronaut", "the mail carrier",
    "a nervous actor", "the coach", "my neighbor", "a tired nurse", "the zookeeper",
)  # fmt: skip
_VERBS: Final = (
    "painted", "forgot", "bought", "cooked", "found", "wanted", "broke", "borrowed", "sold",
    "cleaned", "fixed", "hid", "counted", "wrote about", "dreamed about", "laughed at",
    "carried", "lost", "ordered", "dropped", "washed", "planted", "ate", "sang about",
    "complained about", "photographed", "returned", "invented", "measured", "ignored",
    "polished", "wrapped", "juggled", "knitted", "repaired", "sketched", "delivered", "tasted",
)  # fmt: skip
_OBJECTS: Final = (
    "a purple umbrella", "the birthday cake", "three bananas", "an old guitar", "the fence",
    "a pile of leaves", "the wrong bus", "a tiny boat", "the garden hose", "a new bicycle",
    "the morning paper", "a jar of pickles", "the red kite", "a broken clock", "the winter coat",
    "a stack of letters", "the kitchen sink", "a basket of apples", "the soccer ball", "a hat",
    "the last cookie", "a blue notebook", "the piano", "some sunflowers", "a paper airplane",
    "a bowl of soup", "the silver teapot", "an enormous pumpkin", "the muddy boots", "a violin",
    "the spare tire", "a bag of marbles", "the lemon pie", "a wooden spoon", "the chess set",
)  # fmt: skip
_WHEN: Final = (
    "before the storm", "on Tuesday", "after lunch", "during the game", "last summer",
    "in the rain", "at midnight", "every morning", "without asking", "for no reason",
    "at the beach", "on the weekend", "after school", "in the kitchen", "at the market",
    "yesterday", "with great care", "by accident", "twice", "in a hurry",
    "during the parade", "on a sunny afternoon", "under the bridge", "before breakfast",
)  # fmt: skip
_WHERE: Final = (
    " where {dest} is",
    " how to get to {dest}",
    " where that is",
    " the way to {dest}",
    " which way {dest} is",
    " where to find {dest}",
)
_SMALL_TALK: Final = (
    "is it going to rain today",
    "what time is it",
    "do you like working here",
    "are you a robot",
    "that's a cool robot",
    "I'm late for class",
    "can you carry my bag",
    "where did you come from",
    "is the cafeteria still open",
    "I like your wheels",
    "who built you",
    "nice weather today",
    "sorry, I'm on the phone",
    "hold on, my friend is calling me",
    "what's your name",
    "I'm looking for my keys actually",
    "can you sing a song",
    "do you need help",
    "I have a meeting in five minutes",
    "wow, you can talk",
)


def _random_sentence(rng: random.Random) -> str:
    s = f"{rng.choice(_SUBJECTS)} {rng.choice(_VERBS)} {rng.choice(_OBJECTS)}"
    if rng.random() < 0.6:
        s += f" {rng.choice(_WHEN)}"
    if rng.random() < 0.25:
        s += f" and {rng.choice(_VERBS)} {rng.choice(_OBJECTS)}"
    return s


def empty_utterance(talk: Talk) -> tuple[str, str]:
    """An utterance with no route in it, and its kind (``dont-know``, ``offtopic``, ``vague``)."""
    rng = talk.rng
    talk.dest = talk.name
    x = rng.random()
    if x < 0.4:
        where = rng.choice(_WHERE).format(dest=talk.dest) if rng.random() < 0.7 else ""
        text = talk.say("dont-know", where=where)
        if rng.random() < 0.6:
            tail = talk.say("dont-know-tail")
            text = f"{text}, {tail}" if tail else text
        if rng.random() < 0.3:
            text = f"{talk.say('filler')}, {text}"
        return text, "dont-know"
    if x < 0.75:
        text = _random_sentence(rng)
        if rng.random() < 0.3:
            text = f"{text}. {_random_sentence(rng)}"
        return text, "offtopic"
    if x < 0.82:
        text = f"{rng.choice(_SMALL_TALK)}. {_random_sentence(rng)}"
        return text, "offtopic"
    text = talk.say("vague-goal")
    if rng.random() < 0.4:
        text = f"{talk.say('opener')}, {text}"
    return text, "vague"
