// Placeholder translation unit until the AI sources land; keeps the target a real library.
namespace sitewalk::ai {
const char* libraryName() { return "sitewalk_ai"; }
}  // namespace sitewalk::ai
