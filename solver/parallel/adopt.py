"""Taking over a serial object in a distributed subclass without rebuilding it."""


def adopted(cls, obj):
    """A ``cls`` instance (a subclass of ``obj``'s class) holding ``obj``'s attributes (a shallow copy of
    its ``__dict__``): how the distributed classes take over what the serial scene built -- terms, walls,
    buffers -- and add only their own state."""
    new = cls.__new__(cls)
    new.__dict__.update(obj.__dict__)
    return new
