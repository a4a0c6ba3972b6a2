# tests/support: being written
