"""Which topic of a bag plays which role, for bags of any recorder.

Extraction and replay look their inputs up by *role* (``pose``, ``command``, ``joy``, ...; the
defaults are :data:`ratatouille.core.topics.BAG_ROLES`). ``ros2 bag record`` stores full names
(``/joy``, ``/platform/cmd_vel``), on a Clearpath robot under the robot's namespace
(``/j100_0000/platform/cmd_vel``); the project's recorder before full names wrote the short ones
(``joy``, ``platform/cmd_vel``). So names are matched after normalising:

* a bag topic without a leading slash is the same topic with one (``joy`` = ``/joy``);
* a role's name is resolved as ROS resolves a node's topic in the robot namespace ``NS``: a
  relative name (``platform/cmd_vel``) is looked for as ``/NS/platform/cmd_vel``, then as
  ``/platform/cmd_vel``; an absolute one (``/vtr/odometry``) as itself, then under ``/NS``;
* ``NS`` is given (``--namespace``; ``""`` for none) or found from the bag: the namespace under
  which most of the relative role names are present (none when they are present without one);
* ``--topic ROLE=NAME`` (or a YAML file, :func:`load_topic_file`) gives one role another name,
  resolved the same way.

A required role that the bag lacks (or holds without messages) is a :class:`BagError` naming
each missing role, the names looked for, and the topics the bag does contain.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Mapping

import yaml

from ratatouille.core.topics import BAG_ROLES


class BagError(Exception):
    """A bag that cannot be read or makes no sense; the message names the bag and the problem."""


def absolute(name: str) -> str:
    """A bag's topic name with its leading slash (``joy`` -> ``/joy``)."""
    return "/" + name.lstrip("/")


def _ns(namespace: str) -> str:
    return namespace.strip("/")


def candidates(name: str, namespace: str = "") -> list[str]:
    """The bag names ``name`` may have been recorded as, most specific first."""
    ns = _ns(namespace)
    if name.startswith("/"):
        return [name] + ([f"/{ns}{name}"] if ns else [])
    return ([f"/{ns}/{name}"] if ns else []) + [absolute(name)]


@dataclass(frozen=True)
class TopicNames:
    """How to find the roles in a bag.

    Parameters
    ----------
    namespace : str or None
        The robot namespace (``j100_0000``); ``""`` for none; None to find it from the bag.
    topics : mapping
        Role -> topic name overrides (relative names resolve in the namespace).
    """

    namespace: str | None = None
    topics: Mapping[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        unknown = sorted(set(self.topics) - set(BAG_ROLES))
        if unknown:
            raise ValueError(f"unknown bag role(s) {unknown}: the roles are {', '.join(BAG_ROLES)}")
        for role, name in self.topics.items():
            if not isinstance(name, str) or not name.strip("/"):
                raise ValueError(f"topic for role {role!r} must be a topic name, got {name!r}")


@dataclass
class Resolved:
    """Role -> the bag's topic name (None: optional and absent), and the namespace used."""

    topics: dict
    namespace: str

    def rename(self) -> dict:
        """Bag topic -> the role's default name (what the rest of the code calls it)."""
        return {t: BAG_ROLES[r] for r, t in self.topics.items() if t is not None}


def find_namespace(bag_topics: Iterable[str], names: Iterable[str]) -> str:
    """The robot namespace the bag's topics are under ("" for none).

    Each relative role name present as ``/NS/name`` counts for ``NS``, present as ``/name`` for
    no namespace; the namespace with the most wins, no namespace on a tie with it.

    Raises
    ------
    ValueError
        Two namespaces explain equally many roles (and more than no namespace does).
    """
    have = {absolute(t) for t in bag_topics}
    votes: Counter = Counter()
    for name in {n for n in names if not n.startswith("/")}:
        if absolute(name) in have:
            votes[""] += 1
        for t in have:
            if t.endswith("/" + name) and len(t) > len(name) + 2:
                votes[t[1:-len(name) - 1]] += 1
    if not votes:
        return ""
    best = max(votes.values())
    top = sorted(ns for ns, n in votes.items() if n == best)
    if "" in top:
        return ""
    if len(top) > 1:
        raise ValueError(f"topics under several namespaces ({', '.join('/' + t for t in top)}): "
                         f"give the robot's with --namespace")
    return top[0]


def _listing(available: Mapping[str, tuple[str, int]]) -> str:
    return ", ".join(f"{t} ({typ.split('/')[-1]}, {n})" for t, (typ, n) in sorted(available.items())) or "none"


def resolve(bag, available: Mapping[str, tuple[str, int]], roles: Mapping[str, str],
            names: TopicNames = TopicNames(), required: Iterable[str] = ()) -> Resolved:
    """Find each role of ``roles`` (role -> default name) among the bag's topics.

    Parameters
    ----------
    bag : path
        Named in errors.
    available : mapping
        The bag's ``{topic: (msgtype, message count)}``.
    roles : mapping
        The roles this reader needs, with their default names.
    names : TopicNames
        Namespace and overrides.
    required : iterable of str
        Roles without which the bag is useless; their topics must have messages.

    Raises
    ------
    BagError
        Naming every missing required role, the names looked for and the topics of the bag.
    """
    wanted = {r: names.topics.get(r, default) for r, default in roles.items()}
    have = {}
    for t, info in available.items():
        a = absolute(t)
        if a not in have or info[1] > have[a][1][1]:      # "joy" and "/joy" in one bag: the one with messages
            have[a] = (t, info)
    try:
        ns = find_namespace(available, wanted.values()) if names.namespace is None else _ns(names.namespace)
    except ValueError as exc:
        raise BagError(f"{bag}: {exc}; the bag has: {_listing(available)}") from None
    out, missing = {}, []
    for role, name in wanted.items():
        looked = candidates(name, ns)
        found = [have[c] for c in looked if c in have]
        with_messages = [f for f in found if f[1][1] > 0]
        pick = (with_messages or found or [None])[0]
        out[role] = pick[0] if pick else None
        if role in required and not with_messages:
            if found:
                missing.append(f"role '{role}': {found[0][0]} has no messages")
            else:
                missing.append(f"role '{role}': no topic {' or '.join(looked)}")
    if missing:
        where = f"namespace '/{ns}'" if ns else "no namespace"
        raise BagError(f"{bag}: missing {'; '.join(missing)} ({where}; give --namespace NS or "
                       f"--topic ROLE=NAME); the bag has: {_listing(available)}")
    return Resolved(out, ns)


# ---------------------------------------------------------------- command line
def load_topic_file(path) -> TopicNames:
    """A YAML file ``{namespace: NS, topics: {role: name, ...}}`` (both optional).

    Raises
    ------
    ValueError
        Unreadable file, unknown key or role.
    """
    try:
        data = yaml.safe_load(Path(path).read_text()) or {}
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f"{path}: cannot read the topic file ({exc})") from None
    if not isinstance(data, dict) or set(data) - {"namespace", "topics"}:
        raise ValueError(f"{path}: a topic file holds 'namespace' and 'topics' (role: name), got "
                         f"{sorted(data) if isinstance(data, dict) else type(data).__name__}")
    topics = data.get("topics") or {}
    if not isinstance(topics, dict):
        raise ValueError(f"{path}: 'topics' must map roles to topic names")
    ns = data.get("namespace")
    try:
        return TopicNames(None if ns is None else str(ns), dict(topics))
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None


def topic_names(namespace: str | None = None, items: Iterable[str] = (), file: str | None = None) -> TopicNames:
    """``--namespace``, ``--topic ROLE=NAME`` items and a ``--topics FILE`` combined (the command
    line over the file)."""
    base = load_topic_file(file) if file else TopicNames()
    topics = dict(base.topics)
    for item in items or ():
        role, sep, name = item.partition("=")
        if not sep or not role or not name:
            raise ValueError(f"--topic expects ROLE=NAME, got {item!r}")
        topics[role.strip()] = name.strip()
    return TopicNames(base.namespace if namespace is None else namespace, topics)


def add_arguments(parser) -> None:
    """``--namespace``, ``--topic`` and ``--topics`` on a subcommand."""
    parser.add_argument("--namespace", help="robot namespace of the bag's topics (e.g. j100_0000; '' for none); "
                        "default: found from the bag")
    parser.add_argument("--topic", action="append", default=[], metavar="ROLE=NAME",
                        help=f"the bag topic of one role (roles: {', '.join(BAG_ROLES)})")
    parser.add_argument("--topics", metavar="FILE", help="YAML file {namespace: NS, topics: {ROLE: NAME}}")


def from_arguments(args) -> TopicNames:
    return topic_names(args.namespace, args.topic, args.topics)
