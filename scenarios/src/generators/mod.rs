//! Seeded scenario generators, one family per module.
