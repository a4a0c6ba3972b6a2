# tests/io: being written
