//! # ics-fixture
//!
//! Modular fixtures of thesis chapter 3 (two plates with hole grids, four spherical locators). The fixture planner (§3.4) lands here; see the project README for its status.
