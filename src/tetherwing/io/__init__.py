"""Files at the edge: bounded reads of user files, polars, YAML text, output checks, safe atomic writes, locks."""

from .atomic import atomic_save_figure, atomic_write_bytes, atomic_write_text, make_dir, open_append
from .lock import exclusive, lock_path
from .outputs import STDOUT, check_output_dir, check_output_file, check_outputs, check_side_dir, check_side_file
from .polars import BUILTIN_POLARS, builtin_polar, parse_polar_csv, read_polar_csv
from .reading import MAX_TABLE_BYTES, MAX_TEXT_BYTES, read_user_bytes, read_user_text
from .timeseries import check_timeseries_output, read_timeseries, timeseries_format, write_timeseries
from .yaml_text import format_scalar, format_value, load_yaml, parse_scalar, parse_value

__all__ = ["BUILTIN_POLARS", "MAX_TABLE_BYTES", "MAX_TEXT_BYTES", "STDOUT", "atomic_save_figure", "atomic_write_bytes",
           "atomic_write_text", "builtin_polar", "check_output_dir", "check_output_file", "check_outputs", "check_side_dir",
           "check_side_file", "check_timeseries_output", "make_dir", "open_append",
           "exclusive", "format_scalar", "format_value", "load_yaml", "lock_path", "parse_polar_csv", "parse_scalar",
           "parse_value", "read_polar_csv",
           "read_timeseries", "read_user_bytes", "read_user_text", "timeseries_format", "write_timeseries"]
