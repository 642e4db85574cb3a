#include "bcf_checker.hpp"

#include <minizip/unzip.h>

#include <QString>
#include <QXmlStreamReader>
#include <regex>
#include <set>

namespace sitewalk::core::review::test {

const XmlNode* XmlNode::child(const std::string& n) const {
    for (const auto& c : children)
        if (c.name == n) return &c;
    return nullptr;
}

std::vector<const XmlNode*> XmlNode::all(const std::string& n) const {
    std::vector<const XmlNode*> out;
    for (const auto& c : children)
        if (c.name == n) out.push_back(&c);
    return out;
}

std::string XmlNode::childText(const std::string& n) const {
    const auto* c = child(n);
    return c ? c->text : std::string();
}

std::optional<XmlNode> parseXml(const std::string& bytes, std::string* error) {
    QXmlStreamReader r(QByteArray(bytes.data(), static_cast<qsizetype>(bytes.size())));
    std::vector<XmlNode> stack;
    std::optional<XmlNode> root;
    while (!r.atEnd()) {
        r.readNext();
        if (r.isStartElement()) {
            XmlNode n;
            n.name = r.qualifiedName().toString().toStdString();
            for (const auto& a : r.attributes())
                n.attributes[a.qualifiedName().toString().toStdString()] = a.value().toString().toStdString();
            stack.push_back(std::move(n));
        } else if (r.isCharacters() && !stack.empty()) {
            stack.back().text += r.text().toString().toStdString();
        } else if (r.isEndElement()) {
            XmlNode n = std::move(stack.back());
            stack.pop_back();
            if (stack.empty()) root = std::move(n);
            else stack.back().children.push_back(std::move(n));
        }
    }
    if (r.hasError()) {
        if (error) *error = r.errorString().toStdString() + " at line " + std::to_string(r.lineNumber());
        return std::nullopt;
    }
    if (!root && error) *error = "no root element";
    return root;
}

std::vector<ZipEntry> readZip(const std::filesystem::path& file, std::string* error) {
    std::vector<ZipEntry> out;
    unzFile z = unzOpen64(file.c_str());
    if (!z) {
        if (error) *error = "minizip cannot open " + file.string() + " as a ZIP archive";
        return out;
    }
    for (int rc = unzGoToFirstFile(z); rc == UNZ_OK; rc = unzGoToNextFile(z)) {
        unz_file_info64 info{};
        char name[2048];
        if (unzGetCurrentFileInfo64(z, &info, name, sizeof name, nullptr, 0, nullptr, 0) != UNZ_OK) {
            if (error) *error = "unreadable entry header";
            break;
        }
        ZipEntry e{name, {}};
        if (unzOpenCurrentFile(z) != UNZ_OK) {
            if (error) *error = "cannot open entry " + e.name;
            break;
        }
        char buf[65536];
        int n = 0;
        while ((n = unzReadCurrentFile(z, buf, sizeof buf)) > 0) e.bytes.append(buf, static_cast<std::size_t>(n));
        const int closed = unzCloseCurrentFile(z);  // UNZ_CRCERROR when the data does not match its CRC
        if (n < 0 || closed != UNZ_OK) {
            if (error) *error = "entry " + e.name + " does not read back (minizip error " + std::to_string(n < 0 ? n : closed) + ")";
            break;
        }
        if (e.bytes.size() != info.uncompressed_size && error) *error = "entry " + e.name + " has the wrong size";
        out.push_back(std::move(e));
    }
    unzClose(z);
    return out;
}

namespace {

// ---- the schemas' rules, as the xsd files of BCF-XML release_2_1 give them ----

constexpr int kMany = -1;

struct Particle {
    std::string name;
    int min = 1, max = 1;  // occurrences; kMany: unbounded
    std::string type;      // a complex type below, or a simple one ("xs:string", "Guid", ...)
};
struct Attribute {
    std::string name;
    bool required = false;
    std::string type;
};
struct ComplexType {
    std::vector<Particle> sequence;
    std::vector<Attribute> attributes;
};

const std::map<std::string, ComplexType>& types() {
    static const std::map<std::string, ComplexType> t = {
        // version.xsd
        {"Version", {{{"DetailedVersion", 0, 1, "xs:string"}}, {{"VersionId", false, "xs:string"}}}},
        // project.xsd
        {"ProjectExtension", {{{"Project", 0, 1, "Project"}, {"ExtensionSchema", 1, 1, "xs:anyURI"}}, {}}},
        {"Project", {{{"Name", 0, 1, "xs:string"}}, {{"ProjectId", true, "xs:string"}}}},
        // markup.xsd
        {"Markup",
         {{{"Header", 0, 1, "Header"}, {"Topic", 1, 1, "Topic"}, {"Comment", 0, kMany, "Comment"},
           {"Viewpoints", 0, kMany, "ViewPoint"}},
          {}}},
        {"Header", {{{"File", 1, kMany, "File"}}, {}}},
        {"File",
         {{{"Filename", 0, 1, "xs:string"}, {"Date", 0, 1, "xs:dateTime"}, {"Reference", 0, 1, "xs:string"}},
          {{"IfcProject", false, "IfcGuid"}, {"IfcSpatialStructureElement", false, "IfcGuid"}, {"isExternal", false, "xs:boolean"}}}},
        {"ViewPoint",
         {{{"Viewpoint", 0, 1, "xs:string"}, {"Snapshot", 0, 1, "xs:string"}, {"Index", 0, 1, "xs:int"}},
          {{"Guid", true, "Guid"}}}},
        {"BimSnippet",
         {{{"Reference", 1, 1, "xs:string"}, {"ReferenceSchema", 1, 1, "xs:string"}},
          {{"SnippetType", true, "xs:string"}, {"isExternal", false, "xs:boolean"}}}},
        {"Topic",
         {{{"ReferenceLink", 0, kMany, "xs:string"},
           {"Title", 1, 1, "xs:string"},
           {"Priority", 0, 1, "xs:string"},
           {"Index", 0, 1, "xs:int"},
           {"Labels", 0, kMany, "xs:string"},
           {"CreationDate", 1, 1, "xs:dateTime"},
           {"CreationAuthor", 1, 1, "xs:string"},
           {"ModifiedDate", 0, 1, "xs:dateTime"},
           {"ModifiedAuthor", 0, 1, "xs:string"},
           {"DueDate", 0, 1, "xs:dateTime"},
           {"AssignedTo", 0, 1, "xs:string"},
           {"Stage", 0, 1, "xs:string"},
           {"Description", 0, 1, "xs:string"},
           {"BimSnippet", 0, 1, "BimSnippet"},
           {"DocumentReference", 0, kMany, "DocumentReference"},
           {"RelatedTopic", 0, kMany, "RelatedTopic"}},
          {{"Guid", true, "Guid"}, {"TopicType", false, "xs:string"}, {"TopicStatus", false, "xs:string"}}}},
        {"DocumentReference",
         {{{"ReferencedDocument", 0, 1, "xs:string"}, {"Description", 0, 1, "xs:string"}},
          {{"Guid", false, "Guid"}, {"isExternal", false, "xs:boolean"}}}},
        {"RelatedTopic", {{}, {{"Guid", true, "Guid"}}}},
        {"Comment",
         {{{"Date", 1, 1, "xs:dateTime"},
           {"Author", 1, 1, "xs:string"},
           {"Comment", 1, 1, "xs:string"},
           {"Viewpoint", 0, 1, "CommentViewpoint"},
           {"ModifiedDate", 0, 1, "xs:dateTime"},
           {"ModifiedAuthor", 0, 1, "xs:string"}},
          {{"Guid", true, "Guid"}}}},
        {"CommentViewpoint", {{}, {{"Guid", true, "Guid"}}}},
        // visinfo.xsd
        {"VisualizationInfo",
         {{{"Components", 0, 1, "Components"},
           {"OrthogonalCamera", 0, 1, "OrthogonalCamera"},
           {"PerspectiveCamera", 0, 1, "PerspectiveCamera"},
           {"Lines", 0, 1, "Lines"},
           {"ClippingPlanes", 0, 1, "ClippingPlanes"},
           {"Bitmap", 0, kMany, "Bitmap"}},
          {{"Guid", true, "Guid"}}}},
        {"OrthogonalCamera",
         {{{"CameraViewPoint", 1, 1, "Point"}, {"CameraDirection", 1, 1, "Point"}, {"CameraUpVector", 1, 1, "Point"},
           {"ViewToWorldScale", 1, 1, "xs:double"}},
          {}}},
        {"PerspectiveCamera",
         {{{"CameraViewPoint", 1, 1, "Point"}, {"CameraDirection", 1, 1, "Point"}, {"CameraUpVector", 1, 1, "Point"},
           {"FieldOfView", 1, 1, "FieldOfView"}},
          {}}},
        {"Point", {{{"X", 1, 1, "xs:double"}, {"Y", 1, 1, "xs:double"}, {"Z", 1, 1, "xs:double"}}, {}}},
        {"Lines", {{{"Line", 1, kMany, "Line"}}, {}}},
        {"Line", {{{"StartPoint", 1, 1, "Point"}, {"EndPoint", 1, 1, "Point"}}, {}}},
        {"ClippingPlanes", {{{"ClippingPlane", 0, kMany, "ClippingPlane"}}, {}}},
        {"ClippingPlane", {{{"Location", 1, 1, "Point"}, {"Direction", 1, 1, "Point"}}, {}}},
        {"Bitmap",
         {{{"Bitmap", 1, 1, "BitmapFormat"}, {"Reference", 1, 1, "xs:string"}, {"Location", 1, 1, "Point"},
           {"Normal", 1, 1, "Point"}, {"Up", 1, 1, "Point"}, {"Height", 1, 1, "xs:double"}},
          {}}},
        {"Components",
         {{{"ViewSetupHints", 0, 1, "ViewSetupHints"}, {"Selection", 0, 1, "ComponentSelection"},
           {"Visibility", 1, 1, "ComponentVisibility"}, {"Coloring", 0, 1, "ComponentColoring"}},
          {}}},
        {"ViewSetupHints",
         {{},
          {{"SpacesVisible", false, "xs:boolean"}, {"SpaceBoundariesVisible", false, "xs:boolean"},
           {"OpeningsVisible", false, "xs:boolean"}}}},
        {"ComponentSelection", {{{"Component", 1, kMany, "Component"}}, {}}},
        {"ComponentVisibility", {{{"Exceptions", 0, 1, "ComponentSelection"}}, {{"DefaultVisibility", false, "xs:boolean"}}}},
        {"ComponentColoring", {{{"Color", 1, kMany, "ColorGroup"}}, {}}},
        {"ColorGroup", {{{"Component", 1, kMany, "Component"}}, {{"Color", false, "Color"}}}},
        {"Component",
         {{{"OriginatingSystem", 0, 1, "xs:string"}, {"AuthoringToolId", 0, 1, "xs:string"}},
          {{"IfcGuid", false, "IfcGuid"}}}},
    };
    return t;
}

bool simpleValueOk(const std::string& type, const std::string& v) {
    static const std::regex guid("[a-fA-F0-9]{8}-[a-fA-F0-9]{4}-[a-fA-F0-9]{4}-[a-fA-F0-9]{4}-[a-fA-F0-9]{12}");
    // xs:dateTime; the zone is optional in XML Schema, but SiteWalk always writes one.
    static const std::regex date_time(
        "-?[0-9]{4,}-(0[1-9]|1[0-2])-(0[1-9]|[12][0-9]|3[01])T([01][0-9]|2[0-3]):[0-5][0-9]:[0-5][0-9](\\.[0-9]+)?"
        "(Z|[+-]([01][0-9]|2[0-3]):[0-5][0-9])");
    static const std::regex integer("[+-]?[0-9]+");
    static const std::regex decimal("[+-]?([0-9]+(\\.[0-9]*)?|\\.[0-9]+)([eE][+-]?[0-9]+)?|INF|-INF|NaN");
    static const std::regex ifc_guid("[0-9A-Za-z_$]{22}");
    static const std::regex colour("[0-9A-F]{6}([0-9A-F]{2})?");
    if (type == "xs:string" || type == "xs:anyURI") return true;
    if (type == "Guid") return std::regex_match(v, guid);
    if (type == "xs:dateTime") return std::regex_match(v, date_time);
    if (type == "xs:int") {
        if (!std::regex_match(v, integer)) return false;
        const long long x = std::stoll(v);
        return x >= -2147483648LL && x <= 2147483647LL;
    }
    if (type == "xs:double") return std::regex_match(v, decimal);
    if (type == "FieldOfView") {
        if (!std::regex_match(v, decimal) || v == "NaN") return false;
        const double x = std::stod(v);
        return x >= 45 && x <= 60;
    }
    if (type == "xs:boolean") return v == "true" || v == "false" || v == "1" || v == "0";
    if (type == "IfcGuid") return std::regex_match(v, ifc_guid);
    if (type == "Color") return std::regex_match(v, colour);
    if (type == "BitmapFormat") return v == "PNG" || v == "JPG";
    return false;
}

bool onlySpace(const std::string& s) { return s.find_first_not_of(" \t\r\n") == std::string::npos; }

// Namespace declarations and xsi:schemaLocation hints are allowed on any element.
bool xmlAttribute(const std::string& name) {
    return name == "xmlns" || name.rfind("xmlns:", 0) == 0 || name.rfind("xsi:", 0) == 0;
}

void check(const XmlNode& n, const std::string& type, const std::string& path, std::vector<std::string>& problems) {
    const auto& all = types();
    const auto it = all.find(type);
    if (it == all.end()) {  // a simple type: text only
        if (!n.children.empty()) problems.push_back(path + " holds elements, but is of type " + type);
        if (!n.attributes.empty()) problems.push_back(path + " has attributes, but is of type " + type);
        if (!simpleValueOk(type, n.text)) problems.push_back(path + " = '" + n.text.substr(0, 80) + "' is not a " + type);
        return;
    }
    const ComplexType& ct = it->second;
    if (!onlySpace(n.text)) problems.push_back(path + " holds text, but may hold only elements");
    for (const auto& a : ct.attributes) {
        const auto v = n.attributes.find(a.name);
        if (v == n.attributes.end()) {
            if (a.required) problems.push_back(path + " lacks the required attribute " + a.name);
        } else if (!simpleValueOk(a.type, v->second)) {
            problems.push_back(path + "/@" + a.name + " = '" + v->second + "' is not a " + a.type);
        }
    }
    for (const auto& [name, value] : n.attributes) {
        bool known = xmlAttribute(name);
        for (const auto& a : ct.attributes) known = known || a.name == name;
        if (!known) problems.push_back(path + " has an attribute the schema does not know: " + name);
    }
    // The sequence: each particle in turn takes as many of the next children as it may.
    std::size_t i = 0;
    for (const auto& p : ct.sequence) {
        int count = 0;
        while (i < n.children.size() && n.children[i].name == p.name && (p.max == kMany || count < p.max)) {
            check(n.children[i], p.type, path + "/" + p.name, problems);
            ++i;
            ++count;
        }
        if (count < p.min) problems.push_back(path + " lacks <" + p.name + "> (or it is out of order)");
    }
    if (i < n.children.size())
        problems.push_back(path + " has <" + n.children[i].name + "> where the schema allows no such element there");
}

const ZipEntry* find(const std::vector<ZipEntry>& entries, const std::string& name) {
    for (const auto& e : entries)
        if (e.name == name) return &e;
    return nullptr;
}

}  // namespace

std::vector<std::string> schemaProblems(const XmlNode& root, const std::string& root_type) {
    std::vector<std::string> problems;
    if (root.name != root_type) problems.push_back("the root element is <" + root.name + ">, not <" + root_type + ">");
    check(root, root_type, root.name, problems);
    return problems;
}

std::vector<std::string> archiveProblems(const std::vector<ZipEntry>& entries, std::vector<std::string>* topics) {
    std::vector<std::string> problems;
    static const std::regex guid("[a-fA-F0-9]{8}-[a-fA-F0-9]{4}-[a-fA-F0-9]{4}-[a-fA-F0-9]{4}-[a-fA-F0-9]{12}");
    std::set<std::string> folders, names;
    for (const auto& e : entries) {
        if (!names.insert(e.name).second) problems.push_back("two entries are named " + e.name);
        if (e.name == "bcf.version" || e.name == "project.bcfp") continue;
        const auto slash = e.name.find('/');
        const std::string folder = e.name.substr(0, slash);
        if (slash == std::string::npos || !std::regex_match(folder, guid) ||
            e.name.find('/', slash + 1) != std::string::npos || e.name.find("..") != std::string::npos) {
            problems.push_back("the entry '" + e.name + "' is neither bcf.version nor in a topic folder");
            continue;
        }
        if (slash + 1 == e.name.size()) folders.insert(folder);
    }
    const auto* version = find(entries, "bcf.version");
    if (!version) {
        problems.push_back("no bcf.version");
    } else {
        std::string error;
        const auto root = parseXml(version->bytes, &error);
        if (!root) {
            problems.push_back("bcf.version: " + error);
        } else {
            for (const auto& p : schemaProblems(*root, "Version")) problems.push_back("bcf.version: " + p);
            if (root->attributes.count("VersionId") == 0 || root->attributes.at("VersionId") != "2.1")
                problems.push_back("bcf.version does not say VersionId=\"2.1\"");
        }
    }
    if (const auto* project = find(entries, "project.bcfp")) {
        std::string error;
        const auto root = parseXml(project->bytes, &error);
        if (!root) problems.push_back("project.bcfp: " + error);
        else
            for (const auto& p : schemaProblems(*root, "ProjectExtension")) problems.push_back("project.bcfp: " + p);
    }
    std::set<std::string> topic_folders;
    for (const auto& e : entries) {
        const auto slash = e.name.find('/');
        if (slash != std::string::npos && slash + 1 < e.name.size()) topic_folders.insert(e.name.substr(0, slash));
    }
    for (const auto& t : topic_folders) {
        const std::string where = t + "/markup.bcf";
        if (!folders.count(t)) problems.push_back("no folder entry " + t + "/ (BCF 2.1 asks for one)");
        const auto* markup = find(entries, where);
        if (!markup) {
            problems.push_back("topic folder " + t + " has no markup.bcf");
            continue;
        }
        if (topics) topics->push_back(t);
        std::string error;
        const auto root = parseXml(markup->bytes, &error);
        if (!root) {
            problems.push_back(where + ": " + error);
            continue;
        }
        for (const auto& p : schemaProblems(*root, "Markup")) problems.push_back(where + ": " + p);
        const auto* topic = root->child("Topic");
        if (!topic) continue;
        const auto attr = [&](const char* a) {
            const auto it = topic->attributes.find(a);
            return it == topic->attributes.end() ? std::string() : it->second;
        };
        if (attr("Guid") != t) problems.push_back(where + ": the Topic Guid " + attr("Guid") + " is not the folder's name");
        if (attr("TopicType") != "Issue") problems.push_back(where + ": TopicType '" + attr("TopicType") + "' is not Issue");
        if (attr("TopicStatus") != "Open" && attr("TopicStatus") != "Closed")
            problems.push_back(where + ": TopicStatus '" + attr("TopicStatus") + "' is not Open or Closed");
        if (const auto* p = topic->child("Priority")) {
            static const std::set<std::string> priorities{"Low", "Medium", "High", "Critical"};
            if (!priorities.count(p->text)) problems.push_back(where + ": Priority '" + p->text + "' is not one SiteWalk writes");
        }
        std::set<std::string> viewpoint_guids;
        for (const auto* vp : root->all("Viewpoints")) {
            const std::string vg = vp->attributes.count("Guid") ? vp->attributes.at("Guid") : "";
            viewpoint_guids.insert(vg);
            if (const auto* file = vp->child("Viewpoint")) {
                const auto* bcfv = find(entries, t + "/" + file->text);
                if (!bcfv) {
                    problems.push_back(where + ": its viewpoint file " + file->text + " is not in the archive");
                } else if (const auto vroot = parseXml(bcfv->bytes, &error); !vroot) {
                    problems.push_back(t + "/" + file->text + ": " + error);
                } else {
                    for (const auto& p : schemaProblems(*vroot, "VisualizationInfo"))
                        problems.push_back(t + "/" + file->text + ": " + p);
                    if (!vroot->attributes.count("Guid") || vroot->attributes.at("Guid") != vg)
                        problems.push_back(t + "/" + file->text + ": its Guid is not the one markup.bcf gives it");
                }
            }
            if (const auto* snap = vp->child("Snapshot"))
                if (!find(entries, t + "/" + snap->text))
                    problems.push_back(where + ": its snapshot " + snap->text + " is not in the archive");
        }
        // BCF 2.1: one viewpoint and one snapshot must have these names.
        if (!viewpoint_guids.empty()) {
            bool has_bcfv = false, has_png = false;
            for (const auto* vp : root->all("Viewpoints")) {
                has_bcfv = has_bcfv || vp->childText("Viewpoint") == "viewpoint.bcfv";
                has_png = has_png || vp->childText("Snapshot") == "snapshot.png";
            }
            bool any_bcfv = false, any_png = false;
            for (const auto* vp : root->all("Viewpoints")) {
                any_bcfv = any_bcfv || vp->child("Viewpoint");
                any_png = any_png || vp->child("Snapshot");
            }
            if (any_bcfv && !has_bcfv) problems.push_back(where + ": no viewpoint is named viewpoint.bcfv");
            if (any_png && !has_png) problems.push_back(where + ": no snapshot is named snapshot.png");
        }
        for (const auto* c : root->all("Comment"))
            if (const auto* v = c->child("Viewpoint"))
                if (!v->attributes.count("Guid") || !viewpoint_guids.count(v->attributes.at("Guid")))
                    problems.push_back(where + ": a comment refers to a viewpoint the topic does not have");
    }
    return problems;
}

}  // namespace sitewalk::core::review::test
