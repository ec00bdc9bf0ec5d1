//! Helpers shared by the integration tests. Each test binary compiles this
//! module on its own and uses a part of it.

#![allow(dead_code)]

pub mod contact_helpers;
pub mod operator_helpers;
