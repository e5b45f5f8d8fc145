"""metro.io.read_file_bytes: the bytes of a regular file within a limit, in memory its size."""

import tracemalloc

import pytest

from metro.errors import InputError
from metro.io import read_file_bytes


def test_reads_the_bytes_and_allocates_about_the_file_not_the_limit(tmp_path):
    path = tmp_path / "small.csv"
    path.write_bytes(b"1,2\n" * 250)  # 1000 bytes
    tracemalloc.start()
    try:
        data = read_file_bytes(path, max_bytes=64 << 20)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert data == b"1,2\n" * 250
    assert peak < 100_000  # a read of the limit would allocate 64 MiB


def test_a_file_over_the_limit_is_refused_before_it_is_read(tmp_path):
    path = tmp_path / "big.csv"
    path.write_bytes(b"x" * 101)
    with pytest.raises(InputError, match="101 bytes, more than the limit"):
        read_file_bytes(path, max_bytes=100)
    assert read_file_bytes(path, max_bytes=101) == b"x" * 101
