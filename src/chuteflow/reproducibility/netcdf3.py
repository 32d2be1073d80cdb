"""The netCDF classic format (Unidata's CDF-1 and its 64-bit-offset variant CDF-2): a header,
then the fixed-size variables, then the records of the variables along the unlimited dimension.

A run's file (:mod:`chuteflow.unsteady.output`) is written and read with this module rather than
with ``scipy.io.netcdf_file``: importing ``scipy.io`` imports scipy.sparse and, through scipy's
array-API layer, every numpy submodule, 0.2 s of CPU and a third of ``chuteflow simulate``'s
start-up once the compiled loop no longer needs scipy (2026-12-25).  :func:`write` gives the
bytes ``scipy.io.netcdf_file(path, "w", version=2)`` writes for the same dimensions, variables
and attributes, and so those of xarray's scipy engine (the tests compare them).  It writes the
4- and 8-byte types only (int32, float32, float64), whose values need no padding; :func:`header`
reads any classic file's header, and :func:`records` its records as one memory map.
"""

from __future__ import annotations

import io
import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

MAGIC = b"CDF"
ABSENT = bytes(8)
"""An empty list of dimensions, attributes or variables: a zero tag and a zero count."""
DIMENSION, VARIABLE, ATTRIBUTE = 10, 11, 12
"""Tags of the header's three lists."""
TYPES = {
    1: np.dtype(">i1"),
    2: np.dtype("S1"),
    3: np.dtype(">i2"),
    4: np.dtype(">i4"),
    5: np.dtype(">f4"),
    6: np.dtype(">f8"),
}
"""The classic types by number: byte, char, short, int, float, double (all big-endian)."""
CHAR = 2
WRITTEN = {np.dtype(">i4"): 4, np.dtype(">f4"): 5, np.dtype(">f8"): 6}
"""The types :func:`write` writes, by their big-endian dtype."""


@dataclass(frozen=True)
class Variable:
    """A variable as the header describes it: ``shape`` is that of one record for a record
    variable, ``begin`` the offset of its values (of its part of the first record), ``size`` the
    bytes of its values (of one record).
    """

    dimensions: tuple[str, ...]
    dtype: np.dtype
    shape: tuple[int, ...]
    is_record: bool
    begin: int
    size: int
    attributes: dict


@dataclass(frozen=True)
class Header:
    """A classic file's header: the counted records, the dimensions (``None``: the unlimited one),
    the global attributes and the variables, in the order the file lists them.
    """

    records: int
    dimensions: dict[str, int | None]
    attributes: dict
    variables: dict[str, Variable]

    @property
    def record_size(self) -> int:
        """Bytes of one record: its part of every record variable."""
        return sum(variable.size for variable in self.variables.values() if variable.is_record)

    @property
    def records_start(self) -> int:
        """Offset of the first record (the file's length, if it has no record variable)."""
        return min((v.begin for v in self.variables.values() if v.is_record), default=math.inf)


def write(
    path: str | Path,
    dimensions: Mapping[str, int | None],
    variables: Mapping[str, tuple[tuple[str, ...], np.ndarray, Mapping]],
    attributes: Mapping,
) -> None:
    """Write the CDF-2 file of ``variables`` (name → (dimension names, values, attributes)) at
    ``path``.  ``dimensions`` gives each name its length, ``None`` for the unlimited one, which
    is then each record variable's first dimension (every variable has at least one); the
    record variables have one count of records.  Attributes are text (UTF-8) or int32, float32
    or float64 values.  The variables are stored in the order scipy stores them (fixed-size variables by
    decreasing shape, then the record variables as given), so that the bytes are scipy's.
    """
    scalars = [name for name, (dims, _, _) in variables.items() if not dims]
    if scalars:
        raise ValueError(f"variables {scalars} have no dimension; each is written with at least one")
    dimension_ids = {name: index for index, name in enumerate(dimensions)}
    arrays = {name: _values(f"variable {name!r}", values) for name, (_, values, _) in variables.items()}
    recorded = {name for name, (dims, _, _) in variables.items() if dimensions[dims[0]] is None}
    lengths = {len(arrays[name]) for name in recorded}
    if len(lengths) > 1:
        raise ValueError(f"record variables {sorted(recorded)}: {sorted(lengths)} records; one count is written")
    records = lengths.pop() if lengths else 0
    order = sorted(variables, key=lambda name: (-1,) if name in recorded else arrays[name].shape, reverse=True)
    sizes = {
        name: arrays[name].itemsize * math.prod(arrays[name].shape[name in recorded :]) for name in order
    }  # bytes of the values (of one record's, for a record variable)

    out = io.BytesIO()
    out.write(MAGIC + b"\x02" + _int(records))
    out.write(_int(DIMENSION) + _int(len(dimensions)) if dimensions else ABSENT)
    for name, length in dimensions.items():
        out.write(_name(name) + _int(length or 0))
    out.write(_attributes(attributes))
    out.write(_int(VARIABLE) + _int(len(variables)) if variables else ABSENT)
    positions = {}
    for name in order:
        dims, _, variable_attributes = variables[name]
        out.write(_name(name) + _int(len(dims)) + b"".join(_int(dimension_ids[dim]) for dim in dims))
        out.write(_attributes(variable_attributes) + _int(WRITTEN[arrays[name].dtype]) + _int(sizes[name]))
        positions[name] = out.tell()
        out.write(bytes(8))  # the offset of its values, set below
    begin = out.tell()
    for name in order:  # the fixed-size variables first, then one record's part of each record variable
        out.seek(positions[name])
        out.write(begin.to_bytes(8, "big"))
        begin += sizes[name]
    out.seek(0, io.SEEK_END)
    for name in order:
        if name not in recorded:
            out.write(arrays[name].tobytes())
    for record in range(records):
        for name in order:
            if name in recorded:
                out.write(arrays[name][record : record + 1].tobytes())  # a slice: a scalar would be native-endian
    Path(path).write_bytes(out.getvalue())


def header(path: str | Path) -> Header:
    """The header of the classic (CDF-1 or CDF-2) file at ``path``."""
    with open(path, "rb") as stream:
        reader = _Reader(stream)
        magic = stream.read(4)
        if len(magic) < 4 or magic[:3] != MAGIC:
            raise ValueError(f"{path}: not a netCDF classic file")
        version = magic[3]
        if version not in (1, 2):
            raise ValueError(f"{path}: netCDF classic version {version}; 1 and 2 are read")
        records = reader.int()
        dimensions = {}
        for _ in reader.entries(DIMENSION):
            name = reader.name()
            dimensions[name] = reader.int() or None
        attributes = reader.attributes()
        names = list(dimensions)
        variables = {}
        for _ in reader.entries(VARIABLE):
            name = reader.name()
            dims = tuple(names[reader.int()] for _ in range(reader.int()))
            variable_attributes = reader.attributes()
            dtype, size = TYPES[reader.int()], reader.int()
            begin = int.from_bytes(stream.read(4 * version), "big")
            is_record = bool(dims) and dimensions[dims[0]] is None
            shape = tuple(dimensions[dim] for dim in dims[is_record:])
            variables[name] = Variable(dims, dtype, shape, is_record, begin, size, variable_attributes)
    return Header(records, dimensions, attributes, variables)


def records(path: str | Path, file_header: Header | None = None) -> np.ndarray:
    """The counted records of the file at ``path`` as a read-only memory map of one structured
    value per record, a field per record variable (``records(...)["h"][-1]``: the last record's h);
    ``file_header`` is its :func:`header`, read if not given.
    """
    file_header = header(path) if file_header is None else file_header
    recorded = {name: v for name, v in file_header.variables.items() if v.is_record}
    start = file_header.records_start
    record = np.dtype(
        {
            "names": list(recorded),
            "formats": [(v.dtype, v.shape) for v in recorded.values()],
            "offsets": [v.begin - start for v in recorded.values()],
            "itemsize": file_header.record_size,
        }
    )
    if file_header.records == 0:
        return np.zeros(0, record)
    return np.memmap(path, record, mode="r", offset=start, shape=(file_header.records,))


def fixed(path: str | Path, file_header: Header, name: str) -> np.ndarray:
    """The values of the fixed-size variable ``name`` of the file at ``path``."""
    variable = file_header.variables[name]
    count = math.prod(variable.shape)
    return np.fromfile(path, variable.dtype, count, offset=variable.begin).reshape(variable.shape)


def _values(label: str, values) -> np.ndarray:
    """``values`` as a big-endian array of a :data:`WRITTEN` type; ``label`` names them in the error."""
    array = np.asarray(values)
    dtype = array.dtype.newbyteorder(">")
    if dtype not in WRITTEN:
        raise ValueError(f"{label}: dtype {array.dtype}; int32, float32 and float64 are written")
    return array.astype(dtype)


def _int(value: int) -> bytes:
    return int(value).to_bytes(4, "big", signed=True)


def _name(text: str) -> bytes:
    encoded = text.encode("latin1")
    return _int(len(encoded)) + encoded + bytes(-len(encoded) % 4)


def _attributes(attributes: Mapping) -> bytes:
    if not attributes:
        return ABSENT
    parts = [_int(ATTRIBUTE), _int(len(attributes))]
    for name, value in attributes.items():
        if isinstance(value, str | bytes):
            data = value.encode() if isinstance(value, str) else value
            kind, count = CHAR, len(data)
        else:
            array = _values(f"attribute {name!r}", np.atleast_1d(value))
            data, kind, count = array.tobytes(), WRITTEN[array.dtype], array.size
        parts += [_name(name), _int(kind), _int(count), data, bytes(-len(data) % 4)]
    return b"".join(parts)


class _Reader:
    """The header's fields, read in order from a binary stream."""

    def __init__(self, stream):
        self.stream = stream

    def int(self) -> int:
        return int.from_bytes(self.stream.read(4), "big", signed=True)

    def entries(self, tag: int) -> range:
        found, count = self.int(), self.int()
        if found not in (0, tag):
            raise ValueError(f"netCDF header: list tag {found} where {tag} (or an empty list) belongs")
        return range(count)

    def name(self) -> str:
        count = self.int()
        text = self.stream.read(count).decode("latin1")
        self.stream.read(-count % 4)
        return text

    def attributes(self) -> dict:
        attributes = {}
        for _ in self.entries(ATTRIBUTE):
            name = self.name()
            dtype, count = TYPES[self.int()], self.int()
            data = self.stream.read(count * dtype.itemsize)
            self.stream.read(-len(data) % 4)
            attributes[name] = data.decode() if dtype.kind == "S" else np.frombuffer(data, dtype)
        return attributes
