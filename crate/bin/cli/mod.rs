//! The subcommands, and what they share.

pub mod command;

// Shared by the subcommands.
pub mod args;
pub mod error;
pub mod output;
pub mod progress;
pub mod shard;

// One module per subcommand.
pub mod compare;
pub mod objects;
pub mod oracle;
pub mod oracle_bandit;
pub mod pick;
pub mod policy;
pub mod replay;
pub mod scan;
pub mod settings;
pub mod study;
pub mod table1;
