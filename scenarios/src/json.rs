//! Scenario JSON (DESIGN.md schema): reading with errors that name file, line and field; writing.
