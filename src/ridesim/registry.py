"""One registry per subsystem kind: a name as the vehicle file gives it -> the object that owns it.

A subsystem (a suspension template, a tyre model, a body source, a powertrain mount model, a
seat model) is one object that carries its own name; its package lists its objects in one
``Registry``. The vehicle reader, the builder, the CLI's choices and the docs' tables all read
the registry, so adding a subsystem is its own module plus one line in its package's registry.
"""
from __future__ import annotations

from collections.abc import Iterable, Iterator
from importlib import import_module
from typing import Generic, TypeVar

from ridesim.errors import UserError

T = TypeVar("T")


class Registry(Generic[T]):
    """Name -> object, in registration order. ``kind`` names the subsystem in errors
    ("suspension type", "tyre model", ...). Behaves as a read-only mapping."""

    def __init__(self, kind: str, items: Iterable[T] = ()):
        self.kind = kind
        self._items: dict[str, T] = {}
        for item in items:
            self.add(item)

    @classmethod
    def of_modules(cls, kind: str, package: str, modules: Iterable[str], attr: str) -> "Registry":
        """The objects named ``attr`` in each of the ``modules`` of ``package``, in that order: a
        package's registry is its one list of module names, so a new subsystem is its module
        plus its name there (the modules import the package's base, never the package)."""
        return cls(kind, (getattr(import_module(f"{package}.{m}"), attr) for m in modules))

    def add(self, item: T) -> T:
        """Register ``item`` under its ``name`` (a second object of the same name is a bug)."""
        name = getattr(item, "name")
        if name in self._items:
            raise ValueError(f"{self.kind} {name!r} registered twice")
        self._items[name] = item
        return item

    def get(self, name: str, where: str = "") -> T:
        """The object named ``name``; a UserError naming ``where`` and the choices otherwise."""
        try:
            return self._items[name]
        except (KeyError, TypeError):
            at = f"{where}: " if where else ""
            raise UserError(f"{at}found {name!r}, expected a {self.kind}: one of "
                            f"{', '.join(repr(n) for n in self._items)}") from None

    def names(self) -> tuple[str, ...]:
        return tuple(self._items)

    def __getitem__(self, name: str) -> T:
        return self._items[name]

    def __contains__(self, name: object) -> bool:
        return name in self._items

    def __iter__(self) -> Iterator[str]:
        return iter(self._items)

    def __len__(self) -> int:
        return len(self._items)

    def values(self):
        return self._items.values()

    def items(self):
        return self._items.items()
