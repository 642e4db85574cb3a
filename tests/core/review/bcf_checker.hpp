#pragma once
// Reads a .bcfzip back for the BCF tests: the archive with minizip (a ZIP reader that is not
// the exporter's writer), each XML file with Qt's QXmlStreamReader into a small tree, and
// checks the trees against the rules of buildingSMART's BCF 2.1 schemas (markup.xsd,
// visinfo.xsd, version.xsd, project.xsd of BCF-XML release_2_1), written out here by hand:
// the tests have no network and may not fetch the .xsd files.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sitewalk::core::review::test {

struct XmlNode {
    std::string name;
    std::map<std::string, std::string> attributes;
    std::string text;  // the element's own character data
    std::vector<XmlNode> children;

    const XmlNode* child(const std::string& n) const;
    std::vector<const XmlNode*> all(const std::string& n) const;
    std::string childText(const std::string& n) const;  // "" when absent
};

// The document's root element; nullopt and `error` when it is not well-formed XML 1.0.
std::optional<XmlNode> parseXml(const std::string& bytes, std::string* error);

struct ZipEntry {
    std::string name;
    std::string bytes;
};
// Every entry in archive order; `error` says what is wrong (and the list may be partial) when
// minizip cannot read the archive or an entry's CRC does not match.
std::vector<ZipEntry> readZip(const std::filesystem::path& file, std::string* error);

// The problems of `root` against the schema rules of `root_type` ("Markup", "VisualizationInfo",
// "Version", "ProjectExtension"): required elements and attributes, element order as the xsd
// sequences give it, no element or attribute the schema does not know, simple values (GUID,
// xs:dateTime with a time zone, xs:int, xs:double, xs:boolean, FieldOfView 45..60).
// Empty when it passes.
std::vector<std::string> schemaProblems(const XmlNode& root, const std::string& root_type);

// The problems of a whole archive: bcf.version says 2.1; every entry is bcf.version,
// project.bcfp, a topic folder or a file in one; every topic folder has its folder entry and
// a markup.bcf that passes schemaProblems, whose Topic Guid names the folder; the files its
// Viewpoints name exist and pass; comment viewpoint refs point at its viewpoints; the values
// SiteWalk's mapping allows (TopicType "Issue", TopicStatus Open/Closed, Priority
// Low/Medium/High/Critical). `topics` gets the folder names.
std::vector<std::string> archiveProblems(const std::vector<ZipEntry>& entries, std::vector<std::string>* topics = nullptr);

}  // namespace sitewalk::core::review::test
