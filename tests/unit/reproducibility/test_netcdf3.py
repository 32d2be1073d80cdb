"""The netCDF classic format of a run's file (chuteflow.reproducibility.netcdf3), checked
against scipy's netCDF module: the same bytes written, the same values read.
"""

import numpy as np
import pytest
from scipy.io import netcdf_file

from chuteflow.reproducibility import netcdf3

RNG = np.random.default_rng(3)
DIMENSIONS = {"time": None, "y": 3, "x": 5}
VARIABLES = {
    "h": (("time", "y", "x"), RNG.random((4, 3, 5)), {"units": "m", "_FillValue": np.float64(np.nan)}),
    "mass": (("time",), RNG.random(4), {"long_name": "mass in the domain"}),
    "steps": (("time",), np.arange(4, dtype=np.int32) * 7, {"long_name": "steps", "scale": np.int32(3)}),
    "time": (("time",), np.linspace(0.0, 0.3, 4), {"units": "s"}),
    "y": (("y",), np.linspace(0.0, 1.0, 3), {}),
    "x": (("x",), np.linspace(0.0, 2.0, 5), {"units": "m", "bounds": np.array([0.0, 2.0])}),
    "level": (("y",), np.float32([1.5, 2.5, 3.5]), {}),
}
ATTRIBUTES = {"title": "a run, mu(I)", "scenario": '{"slope_deg": 26.0, "note": "\\u00e9"}'}


def scipy_file(path, version=2):
    with netcdf_file(path, "w", version=version) as writer:
        writer._attributes.update(ATTRIBUTES)
        for name, size in DIMENSIONS.items():
            writer.createDimension(name, size)
        for name, (dims, values, attributes) in VARIABLES.items():
            variable = writer.createVariable(name, values.dtype, dims)
            for key, value in attributes.items():
                setattr(variable, key, value)
            variable[:] = values


def test_the_bytes_written_are_scipys(tmp_path):
    netcdf3.write(tmp_path / "ours.nc", DIMENSIONS, VARIABLES, ATTRIBUTES)
    scipy_file(tmp_path / "scipy.nc")
    assert (tmp_path / "ours.nc").read_bytes() == (tmp_path / "scipy.nc").read_bytes()


@pytest.mark.parametrize("version", [1, 2])
def test_a_scipy_file_is_read_back_value_for_value(tmp_path, version):
    path = tmp_path / "scipy.nc"
    scipy_file(path, version)
    header = netcdf3.header(path)
    assert header.records == 4
    assert header.dimensions == DIMENSIONS
    assert header.attributes == ATTRIBUTES
    assert list(header.variables) == ["x", "y", "level", "h", "mass", "steps", "time"]  # scipy's order
    records = netcdf3.records(path, header)
    for name, (dims, values, attributes) in VARIABLES.items():
        variable = header.variables[name]
        assert variable.dimensions == dims and variable.is_record == (dims[0] == "time")
        read = records[name] if variable.is_record else netcdf3.fixed(path, header, name)
        np.testing.assert_array_equal(read, values)
        assert read.dtype == values.dtype.newbyteorder(">")
        assert variable.attributes.keys() == attributes.keys()
        for key, value in attributes.items():
            np.testing.assert_array_equal(variable.attributes[key], value)
    with netcdf_file(path, "r", mmap=False) as reader:
        assert header.record_size == reader._recsize


def test_a_file_without_records_reads_as_no_records(tmp_path):
    path = tmp_path / "empty.nc"
    netcdf3.write(
        path, {"time": None, "x": 2}, {"time": (("time",), np.zeros(0), {}), "x": (("x",), np.ones(2), {})}, {}
    )
    header = netcdf3.header(path)
    assert header.records == 0 and len(netcdf3.records(path, header)) == 0
    np.testing.assert_array_equal(netcdf3.fixed(path, header, "x"), [1.0, 1.0])


def test_what_is_not_written_is_refused_by_name(tmp_path):
    with pytest.raises(ValueError, match="variable 'n': dtype int64; int32, float32 and float64 are written"):
        netcdf3.write(tmp_path / "f.nc", {"x": 2}, {"n": (("x",), np.arange(2), {})}, {})
    with pytest.raises(ValueError, match=r"record variables \['a', 'b'\]: \[2, 3\] records"):
        netcdf3.write(
            tmp_path / "f.nc",
            {"time": None},
            {"a": (("time",), np.zeros(2), {}), "b": (("time",), np.zeros(3), {})},
            {},
        )
    with pytest.raises(ValueError, match=r"variables \['t'\] have no dimension"):
        netcdf3.write(tmp_path / "f.nc", {}, {"t": ((), np.float64(1.0), {})}, {})
    (tmp_path / "text.nc").write_text("not netCDF")
    (tmp_path / "short.nc").write_bytes(b"CDF")
    for name in ("text.nc", "short.nc"):
        with pytest.raises(ValueError, match="not a netCDF classic file"):
            netcdf3.header(tmp_path / name)
