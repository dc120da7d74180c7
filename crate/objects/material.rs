//! What an object's parts are made of, and the friction that follows from it.

use serde::{Deserialize, Serialize};

/// The surface material of a part. It fixes the part's Coulomb friction coefficient against hard surfaces
/// ([`Material::friction`]) and against the rubber pads ([`Material::rubber_pad_friction`]); rapier
/// combines a pair's two coefficients (by default their average).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[serde(rename_all = "snake_case")]
pub enum Material {
    /// Varnished or bare hardwood (toy blocks, rulers, spoons).
    Wood,
    /// Hard moulded plastic (ABS, polypropylene, polystyrene).
    #[default]
    Plastic,
    /// Soft rubber or PVC (bulbs, soles, figurines).
    Rubber,
    /// Stainless steel or cast zinc/aluminium.
    Metal,
    /// Glass.
    Glass,
    /// Glazed ceramic.
    Ceramic,
    /// Cardboard and paper.
    Cardboard,
    /// Woven fabric (a shoe's upper).
    Fabric,
}

impl Material {
    /// Coulomb friction coefficient of the material against a hard, dry counter-surface: the table, the
    /// finger plates and the palm (the rubber pads use [`Material::rubber_pad_friction`]).
    ///
    /// One figure per material, from tabulated clean, dry pairs (docs/objects.md, "Friction of the
    /// materials"); rapier averages a pair's two coefficients, so each figure is the material's against
    /// metal or wood, as the tables give them:
    /// - wood 0.45: the middle of wood-metal 0.2-0.6 and wood-wood 0.25-0.5 (Engineering ToolBox,
    ///   "Friction and Friction Coefficients"; The Physics Hypertextbook, "Friction"; Lust, "Engineering
    ///   Guide CDA3000", Table 7.21, wood on steel 0.45-0.75 static);
    /// - plastic 0.3 (polypropylene, polyethylene, polystyrene, ABS): steel-polythene 0.2 and
    ///   steel-polystyrene 0.3-0.35 (Engineering ToolBox), steel on plastic 0.20-0.45 (Lust);
    /// - metal 0.5 (stainless steel, cast zinc, aluminium): dry metal pairs 0.47-0.80 (Engineering
    ///   ToolBox's steel-steel, aluminium-steel; Hypertextbook's steel-steel 0.58), wood-metal 0.2-0.6;
    /// - glass 0.5: glass-metal 0.5-0.7 clean and dry (Engineering ToolBox; Schneider Company,
    ///   "Coefficient of Friction Reference Chart");
    /// - glazed ceramic 0.5: no pair found; a glaze is a glass, so glass-metal's figure (assumed);
    /// - rubber 0.8 (soft PVC, TPE, rubber): rubber-concrete 1.0 static, 0.6-0.85 sliding (Engineering
    ///   ToolBox);
    /// - cardboard 0.5: no pair found (assumed);
    /// - fabric 0.5: no fabric pair found; leather-metal 0.4 (Schneider) and 0.56 (Hypertextbook) as the
    ///   nearest (assumed).
    #[expect(
        clippy::match_same_arms,
        reason = "each material's figure comes from its own source; several of them agree"
    )]
    pub fn friction(self) -> f32 {
        match self {
            Material::Wood => 0.45,
            Material::Plastic => 0.3,
            Material::Rubber => 0.8,
            Material::Metal => 0.5,
            Material::Glass => 0.5,
            Material::Ceramic => 0.5,
            Material::Cardboard => 0.5,
            Material::Fabric => 0.5,
        }
    }

    /// Coulomb friction coefficient of the material against the gripper's rubber soft tip
    /// (`basic_soft_tip`).
    ///
    /// Source: the Engineering ToolBox table "Friction and Friction Coefficients" gives rubber on dry
    /// concrete 0.6-0.85 (as quoted by hypertextbook.com, "Coefficient of friction, rubber on concrete",
    /// 2006), and physics texts rubber on concrete 1.0 static, 0.8 kinetic (Serway and Beichner, Table
    /// 5.2). No table of rubber against each of the catalog's materials was found, so every material gets
    /// the middle of that range, 0.7: dry rubber's friction on hard surfaces comes mostly from the
    /// rubber's adhesion and hysteresis, so it varies less with the counter-surface than hard-on-hard
    /// friction does. An assumption beyond the sourced range (docs/physics.md).
    pub fn rubber_pad_friction(self) -> f32 {
        0.7
    }

    /// The material's name in the JSON and the CLI table.
    pub fn name(self) -> &'static str {
        match self {
            Material::Wood => "wood",
            Material::Plastic => "plastic",
            Material::Rubber => "rubber",
            Material::Metal => "metal",
            Material::Glass => "glass",
            Material::Ceramic => "ceramic",
            Material::Cardboard => "cardboard",
            Material::Fabric => "fabric",
        }
    }
}
