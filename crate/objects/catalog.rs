//! The catalog: the paper's 30 objects in the order of Table 1, looked up by kebab-case id.

use super::{household, kitchen, medical, toys, ObjectError, ObjectSpec, ObjectSummary};

/// Builds one object of the catalog.
type Builder = fn() -> ObjectSpec;

/// (id, builder) for every object, in the order of the paper's Table 1.
const ENTRIES: [(&str, Builder); 30] = [
    ("brush", household::brush),
    ("packing-tape", household::packing_tape),
    ("purple-marker", household::purple_marker),
    ("red-bowl", kitchen::red_bowl),
    ("red-bucket", household::red_bucket),
    ("shoe", household::shoe),
    ("stamp", household::stamp),
    ("whiteout", household::whiteout),
    ("wooden-spoon", kitchen::wooden_spoon),
    ("big-syringe", medical::big_syringe),
    ("blue-salt-shaker", kitchen::blue_salt_shaker),
    ("bottle-top", kitchen::bottle_top),
    ("garlic-press", kitchen::garlic_press),
    ("gyro-bowl", kitchen::gyro_bowl),
    ("metal-pitcher", kitchen::metal_pitcher),
    ("mug", kitchen::mug),
    ("round-salt-shaker", kitchen::round_salt_shaker),
    ("sippy-cup", kitchen::sippy_cup),
    ("triangle-block", toys::triangle_block),
    ("vanilla", kitchen::vanilla),
    ("wooden-train", toys::wooden_train),
    ("clear-pitcher", kitchen::clear_pitcher),
    ("dragon", toys::dragon),
    ("epipen", medical::epipen),
    ("helicopter", toys::helicopter),
    ("icosahedron", toys::icosahedron),
    ("ruler", household::ruler),
    ("syringe", medical::syringe),
    ("toy-egg", toys::toy_egg),
    ("yellow-boat", toys::yellow_boat),
];

/// All 30 objects, in the order of the paper's Table 1.
pub fn catalog() -> Vec<ObjectSpec> {
    ENTRIES.iter().map(|(_, build)| build()).collect()
}

/// The ids of all objects, in the order of the paper's Table 1.
pub fn ids() -> Vec<&'static str> {
    ENTRIES.iter().map(|(id, _)| *id).collect()
}

/// The object with this kebab-case id (e.g. `clear-pitcher`).
pub fn by_id(id: &str) -> Result<ObjectSpec, ObjectError> {
    ENTRIES.iter().find(|(known, _)| *known == id).map(|(_, build)| build()).ok_or_else(|| ObjectError::UnknownId {
        id: id.to_owned(),
        known: ids().into_iter().map(str::to_owned).collect(),
    })
}

/// The `objects` listing: one summary per object, in the order of the paper's Table 1.
pub fn summaries() -> Vec<ObjectSummary> {
    catalog().iter().map(ObjectSpec::summary).collect()
}
