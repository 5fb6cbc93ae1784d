//! Integration and trybuild tests live in `tests/`; this library is empty.
